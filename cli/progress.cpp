#include "cli/progress.hpp"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

namespace hal::cli {
namespace {

constexpr std::size_t bar_width = 24;
constexpr auto redraw_interval = std::chrono::milliseconds(100);

std::size_t terminal_columns() {
    winsize size{};
    if (ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col >= 20) return size.ws_col;
    return 80;
}

std::size_t code_points(const std::string& s) {
    std::size_t n = 0;
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
}

// The end of `s` in at most `width` code points, "..." first when cut.
std::string tail(const std::string& s, std::size_t width) {
    if (code_points(s) <= width) return s;
    if (width <= 3) return std::string(width, '.');
    std::size_t keep = width - 3, start = s.size();
    for (std::size_t n = 0; start > 0 && n < keep;) {
        --start;
        if ((static_cast<unsigned char>(s[start]) & 0xC0) != 0x80) ++n;
    }
    return "..." + s.substr(start);
}

}  // namespace

std::string first_line_of(const std::string& reason) {
    std::string line = reason.substr(0, reason.find('\n'));
    constexpr std::string_view prefix = "hal: error: ";
    if (line.starts_with(prefix)) line.erase(0, prefix.size());
    return line;
}

Progress::Progress(std::ostream& out, Style style, std::size_t total) : out_(out), style_(style), total_(total) {}

Progress::Style Progress::style_for(int fd, bool quiet) {
    if (quiet) return Style::quiet;
    return isatty(fd) ? Style::terminal : Style::lines;
}

void Progress::started(const std::string& path) {
    if (style_ != Style::terminal) return;
    std::lock_guard lock(mutex_);
    current_ = path;
    draw_locked(false);
}

void Progress::succeeded(const std::string& path, std::size_t dofs, std::size_t atoms) {
    std::lock_guard lock(mutex_);
    ++done_;
    finished_locked(fmt::format("{}: {} dof{}, {} atom{}", path, dofs, dofs == 1 ? "" : "s", atoms,
                                atoms == 1 ? "" : "s"));
}

void Progress::succeeded(const std::string& path, const std::string& summary) {
    std::lock_guard lock(mutex_);
    ++done_;
    finished_locked(fmt::format("{}: {}", path, summary));
}

void Progress::failed(const std::string& path, const std::string& reason) {
    std::lock_guard lock(mutex_);
    ++done_;
    ++failures_;
    finished_locked(fmt::format("{}: failed: {}", path, first_line_of(reason)));
}

void Progress::finished_locked(const std::string& line) {
    if (style_ == Style::lines) out_ << fmt::format("[{}/{}] {}\n", done_, total_, line) << std::flush;
    else if (style_ == Style::terminal) draw_locked(done_ == total_);
}

void Progress::draw_locked(bool force) {
    auto now = std::chrono::steady_clock::now();
    if (!force && drawn_ && now - last_draw_ < redraw_interval) return;
    last_draw_ = now;
    drawn_ = true;
    std::size_t filled = total_ ? bar_width * done_ / total_ : bar_width;
    std::string line = fmt::format("[{}{}] {}/{}", std::string(filled, '#'), std::string(bar_width - filled, '.'),
                                   done_, total_);
    if (failures_) line += fmt::format(", {} failed", failures_);
    std::size_t columns = terminal_columns() - 1;  // never wrap
    if (done_ < total_ && !current_.empty() && code_points(line) + 2 < columns)
        line += "  " + tail(current_, columns - code_points(line) - 2);
    out_ << '\r' << line << "\033[K" << std::flush;
}

void Progress::finish() {
    std::lock_guard lock(mutex_);
    if (style_ != Style::terminal || !drawn_) return;
    if (done_ < total_) draw_locked(true);  // the last file redrew the line already
    out_ << '\n' << std::flush;
}

}  // namespace hal::cli
