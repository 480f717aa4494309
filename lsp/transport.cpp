#include "lsp/transport.hpp"

#include <cctype>
#include <charconv>

namespace hal::lsp {
namespace {

constexpr std::size_t max_body = std::size_t{256} << 20;

// Case-insensitive "Content-Length:" header, its value; nullopt if the line is another header.
std::optional<std::size_t> content_length(std::string_view line, bool& malformed) {
    constexpr std::string_view name = "content-length:";
    if (line.size() < name.size()) return std::nullopt;
    for (std::size_t i = 0; i < name.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(line[i])) != name[i]) return std::nullopt;
    std::string_view value = line.substr(name.size());
    while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) value.remove_prefix(1);
    while (!value.empty() && (value.back() == ' ' || value.back() == '\t')) value.remove_suffix(1);
    std::size_t n = 0;
    auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc{} || end != value.data() + value.size()) {
        malformed = true;
        return std::nullopt;
    }
    return n;
}

}  // namespace

ReadStatus read_message(std::istream& in, std::string& body) {
    std::optional<std::size_t> length;
    bool malformed = false, any_line = false;
    std::string line;
    while (true) {
        if (!std::getline(in, line)) return ReadStatus::end;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) {
            if (!any_line) continue;  // stray blank lines between messages
            break;
        }
        any_line = true;
        if (std::optional<std::size_t> n = content_length(line, malformed)) length = n;
    }
    if (!length || malformed || *length > max_body) {
        if (length && *length <= max_body) in.ignore(static_cast<std::streamsize>(*length));
        return in ? ReadStatus::bad_header : ReadStatus::end;
    }
    body.resize(*length);
    in.read(body.data(), static_cast<std::streamsize>(*length));
    if (static_cast<std::size_t>(in.gcount()) != *length) return ReadStatus::end;
    return ReadStatus::message;
}

void write_message(std::ostream& out, std::string_view body) {
    out << "Content-Length: " << body.size() << "\r\n\r\n";
    out.write(body.data(), static_cast<std::streamsize>(body.size()));
    out.flush();
}

}  // namespace hal::lsp
