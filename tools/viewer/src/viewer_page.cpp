// SPDX-License-Identifier: MIT
#include "dgap/viewer/viewer_page.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "viewer_assets.hpp"

namespace dgap::viewer {

namespace {

/// Text for an HTML text node or attribute.
std::string Escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string PageHead(const std::string& title) {
  return std::string("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n") +
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n" +
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; " +
         "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: file: 'self'\">\n" +
         "<title>" + Escaped(title) + "</title>\n<style>\n" + kViewerCss + "</style>\n</head>\n" +
         "<body>\n<div id=\"dgap-viewer\"></div>\n";
}

}  // namespace

std::string ViewerPage(const std::vector<std::string>& episodes, const std::string& title) {
  std::string page = PageHead(title);
  for (const std::string& bytes : episodes) {
    page += "<script type=\"application/x-dgap-viewer\">" + Base64(bytes) + "</script>\n";
  }
  page += std::string("<script>\n") + kViewerJs + "</script>\n</body>\n</html>\n";
  return page;
}

std::string ReportPage(const nlohmann::json& report, const std::string& title) {
  std::string data = report.dump();
  // "</" inside a script element would end it early; JSON allows the escaped form.
  for (std::size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at)) {
    data.replace(at, 2, "<\\/");
  }
  return PageHead(title) + "<script type=\"application/json\" id=\"dgap-report\">" + data +
         "</script>\n<script>\n" + kReportJs + "</script>\n</body>\n</html>\n";
}

std::string Base64(const std::string& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 |
                       static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63],
            kAlphabet[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v =
        static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], '='};
  }
  return out;
}

void WriteFile(const std::string& path, const std::string& text) {
  const std::filesystem::path file(path);
  std::error_code error;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), error);
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace dgap::viewer
