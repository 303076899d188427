// SPDX-License-Identifier: MIT
#pragma once

// The files of tools/viewer/web/, compiled in by cmake/EmbedText.cmake (viewer_assets.cpp in
// the build tree).

namespace dgap::viewer {

extern const char* const kViewerJs;   ///< web/viewer.js
extern const char* const kViewerCss;  ///< web/viewer.css
extern const char* const kReportJs;   ///< web/report.js

}  // namespace dgap::viewer
