// The look and the self-check of autoland's HTML pages (the evaluation report, the mission page): one
// style sheet, and a script that sets <body data-status> to "ok" once every <figure data-figure> has
// drawn content and every picture decoded (what the headless-browser tests read).
#pragma once

#include <string>
#include <vector>

namespace autoland::eval {

const char* pageStyle();
const char* pageSelfCheckScript();
std::string htmlEscape(const std::string& s);
std::string jpegDataUri(const std::vector<unsigned char>& jpeg);
// v with `digits` decimals, or a dash (&ndash;) where it is not finite: a table cell of a page.
std::string formatFixed(double v, int digits);

}  // namespace autoland::eval
