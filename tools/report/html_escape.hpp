// Text into HTML: escaping of element text and attribute values, and percent-encoding of a relative
// link. Internal to tools/report.
#pragma once

#include <string>

namespace imitfilm::report {

// & < > " ' become entities; every other byte is kept (UTF-8 passes through).
std::string html_escape(const std::string& s);
// Every byte outside A-Z a-z 0-9 - . _ ~ / becomes %XX, so a file name is a safe relative href.
std::string url_encode_path(const std::string& s);

}  // namespace imitfilm::report
