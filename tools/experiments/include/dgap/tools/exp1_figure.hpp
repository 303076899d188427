// SPDX-License-Identifier: MIT
#pragma once

// `dgap exp1 --figure`: a grid of Experiment 1 trials, one per outcome class (the first trial
// of each class in the seed's stream, then further ones to fill the grid), drawn with the
// renderer. Without the renderer compiled in, asking for a figure is an input error.

#include <string>

#include "dgap/tools/exp1.hpp"

#ifdef DGAP_HAVE_RENDER
#include "dgap/render/exp1_figure.hpp"
#endif

namespace dgap::tools {

/// @throws sim::InputError when this build has no renderer.
void CheckExp1FigureSupported();

#ifdef DGAP_HAVE_RENDER
/// Up to `max_panels` trials among the first options.trials: one of each outcome class found,
/// in Exp1Outcome order, then second ones in the same order.
render::Exp1FigureRecord MakeExp1Figure(const Exp1Options& options, int max_panels = 6);
#endif

/// Draws MakeExp1Figure(options) and writes it as a PNG to `path`.
/// @throws sim::InputError without a renderer or when the file cannot be written.
void WriteExp1Figure(const Exp1Options& options, const std::string& path);

}  // namespace dgap::tools
