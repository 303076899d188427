// SPDX-License-Identifier: MIT
#pragma once

// Self-contained HTML pages: the episode viewer (one or more episodes side by side, in lockstep)
// and the results report. The JavaScript and CSS of tools/viewer/web/ are compiled in (CMake
// embeds them) and inlined into every page together with the data: a page needs no network.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dgap::viewer {

/// The viewer page of `episodes`, each the bytes of CompressViewerData, shown left to right.
std::string ViewerPage(const std::vector<std::string>& episodes, const std::string& title);

/// The report page over `report` (the document report.js reads; see WriteReport).
std::string ReportPage(const nlohmann::json& report, const std::string& title);

/// RFC 4648 base64 of `bytes`, without line breaks.
std::string Base64(const std::string& bytes);

/// Writes `text` to `path`, creating its parent directories.
/// @throws std::runtime_error naming the path when it cannot be written.
void WriteFile(const std::string& path, const std::string& text);
/// The bytes of the file at `path`. @throws std::runtime_error naming the path.
std::string ReadFile(const std::string& path);

}  // namespace dgap::viewer
