// SPDX-License-Identifier: MIT
#include "dgap/angles.hpp"
