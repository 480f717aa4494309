#include "runtime/value_text.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace hal::runtime {

void append_value(std::string& out, double v) {
    char buffer[400];  // the longest "{:.6f}" of a double is 317 characters
    char* end = fmt::format_to(buffer, "{:.6f}", v);
    if (std::find(buffer, end, '.') != end) {
        while (end[-1] == '0') --end;
        if (end[-1] == '.') --end;
    }
    if (end - buffer == 2 && buffer[0] == '-' && buffer[1] == '0') {
        out += '0';
        return;
    }
    out.append(buffer, end);
}

}  // namespace hal::runtime
