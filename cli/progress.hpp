// Progress of a batch on standard error, from any thread.
//
// On a terminal: one line redrawn with '\r' — a bar, done/total, failures so
// far, the file most recently started. Elsewhere (a log, a pipe): one plain
// line per finished file, in the order files finish:
//
//   [3/89] walk/16_01.amc: 62 dofs, 1234 atoms
//   [4/89] bad.bvh: failed: bad.bvh:20:10: error[E113]: 'NaN' is not a finite number
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

namespace hal::cli {

class Progress {
public:
    enum class Style { quiet, terminal, lines };

    Progress(std::ostream& out, Style style, std::size_t total);

    // Terminal when `fd` is one, else lines; quiet when `quiet`.
    static Style style_for(int fd, bool quiet);

    void started(const std::string& path);
    void succeeded(const std::string& path, std::size_t dofs, std::size_t atoms);
    void succeeded(const std::string& path, const std::string& summary);  // "[k/N] path: summary"
    void failed(const std::string& path, const std::string& reason);
    // Ends the redrawn line (terminal), so what follows starts on its own line.
    void finish();

private:
    void finished_locked(const std::string& line);
    void draw_locked(bool force);

    std::ostream& out_;
    Style style_;
    std::size_t total_, done_ = 0, failures_ = 0;
    std::string current_;
    std::chrono::steady_clock::time_point last_draw_{};
    bool drawn_ = false;
    std::mutex mutex_;
};

// The first line of a report, without the "hal: error: " of a plain error.
std::string first_line_of(const std::string& reason);

}  // namespace hal::cli
