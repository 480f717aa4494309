#include "measures/opensim_mot.hpp"

#include <charconv>
#include <cmath>
#include <set>

namespace hal::measures {
namespace {

constexpr std::size_t max_row_errors = 20;
constexpr double pi = 3.14159265358979323846;

struct Line {
    std::string_view text;  // without its line break
};

std::vector<Line> split_lines(std::string_view text) {
    std::vector<Line> lines;
    std::size_t at = 0;
    while (at < text.size()) {
        std::size_t nl = text.find('\n', at);
        std::size_t stop = nl == std::string_view::npos ? text.size() : nl;
        std::string_view line = text.substr(at, stop - at);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back({line});
        at = nl == std::string_view::npos ? text.size() : nl + 1;
    }
    return lines;
}

bool blank(char c) { return c == ' ' || c == '\t'; }

std::vector<std::string_view> fields(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && blank(line[i])) ++i;
        std::size_t start = i;
        while (i < line.size() && !blank(line[i])) ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && blank(s.back())) s.remove_suffix(1);
    return s;
}

std::optional<double> number(std::string_view s) {
    double v = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<long> whole(std::string_view s) {
    long v = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || v < 0) return std::nullopt;
    return v;
}

bool is_translation(std::string_view label) {
    return label.size() > 3 && (label.ends_with("_tx") || label.ends_with("_ty") || label.ends_with("_tz"));
}

// A header count: its value and where it was written.
struct Count {
    long value = 0;
    std::string_view at;
};

}  // namespace

int MotTable::find(std::string_view label) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i].label == label) return static_cast<int>(i);
    return -1;
}

std::optional<MotTable> read_mot(const SourceFile& file, Diagnostics& d) {
    const std::size_t errors_before = d.size();
    const std::string_view text = file.text();
    std::vector<Line> lines = split_lines(text);
    MotTable table;
    const Span end_of_file{static_cast<std::uint32_t>(text.size()), static_cast<std::uint32_t>(text.size())};
    if (lines.empty()) {
        d.error("E401", end_of_file, "missing 'endheader': the file is empty");
        return std::nullopt;
    }
    table.name = std::string(trim(lines[0].text));

    // header
    std::optional<Count> rows, cols;
    bool in_degrees = true;
    std::size_t i = 1;
    bool ended = false;
    for (; i < lines.size(); ++i) {
        std::string_view line = trim(lines[i].text);
        if (line == "endheader") {
            ended = true;
            ++i;
            break;
        }
        std::string_view key, value;
        if (std::size_t eq = line.find('='); eq != std::string_view::npos) {
            key = trim(line.substr(0, eq));
            value = trim(line.substr(eq + 1));
        } else if (std::vector<std::string_view> f = fields(line); f.size() == 2) {
            key = f[0];
            value = f[1];
        }
        if (key == "nRows" || key == "datarows" || key == "nColumns" || key == "datacolumns") {
            std::optional<long> n = whole(value);
            if (!n) {
                d.error("E402", value.empty() ? file.span_of(line) : file.span_of(value),
                        "'" + std::string(key) + "' needs a whole number, found '" + std::string(value) + "'");
                continue;
            }
            (key == "nRows" || key == "datarows" ? rows : cols) = Count{*n, value};
        } else if (key == "inDegrees") {
            if (value == "yes") in_degrees = true;
            else if (value == "no") in_degrees = false;
            else
                d.error("E402", value.empty() ? file.span_of(line) : file.span_of(value),
                        "'inDegrees' is 'yes' or 'no', found '" + std::string(value) + "'");
        }
    }
    if (!ended) {
        d.error("E401", end_of_file, "missing 'endheader' after the header");
        return std::nullopt;
    }

    // labels
    while (i < lines.size() && trim(lines[i].text).empty()) ++i;
    if (i == lines.size()) {
        d.error("E403", end_of_file, "missing the column labels after 'endheader'");
        return std::nullopt;
    }
    std::vector<std::string_view> labels = fields(lines[i].text);
    if (labels.at(0) != "time") {
        d.error("E403", file.span_of(labels[0]), "the first column is 'time', found '" + std::string(labels[0]) + "'");
        return std::nullopt;
    }
    std::set<std::string_view> seen;
    for (std::size_t c = 1; c < labels.size(); ++c) {
        if (!seen.insert(labels[c]).second) d.error("E403", file.span_of(labels[c]), "duplicate column '" + std::string(labels[c]) + "'");
        table.columns.push_back({std::string(labels[c]), is_translation(labels[c]), {}});
    }
    if (cols && static_cast<std::size_t>(cols->value) != labels.size())
        d.error("E407", file.span_of(cols->at),
                "the header says " + std::to_string(cols->value) + " columns, the labels name " + std::to_string(labels.size()));
    if (d.size() > errors_before) return std::nullopt;
    const std::size_t label_line = i++;

    // rows
    std::size_t row_errors = 0;
    std::string_view last_time;
    for (; i < lines.size() && row_errors < max_row_errors; ++i) {
        std::string_view line = lines[i].text;
        if (trim(line).empty()) continue;
        std::vector<std::string_view> f = fields(line);
        if (f.size() != labels.size()) {
            Span at = f.size() > labels.size() ? file.span_of(f[labels.size()]) : file.span_of(trim(line));
            d.error("E404", at,
                    "a row has " + std::to_string(labels.size()) + " values, this one " + std::to_string(f.size()));
            ++row_errors;
            continue;
        }
        bool ok = true;
        std::vector<double> values(f.size());
        for (std::size_t c = 0; c < f.size() && ok; ++c) {
            std::optional<double> v = number(f[c]);
            if (!v) {
                d.error("E405", file.span_of(f[c]), "expected a number, found '" + std::string(f[c]) + "'");
                ++row_errors;
                ok = false;
            } else {
                values[c] = *v;
            }
        }
        if (!ok) continue;
        if (!table.times.empty() && values[0] <= table.times.back()) {
            Diagnostic& e = d.error("E406", file.span_of(f[0]),
                                    "time " + std::string(f[0]) + " does not increase on the row before");
            e.notes.push_back({"the previous row's time", file.span_of(last_time)});
            ++row_errors;
            continue;
        }
        last_time = f[0];
        table.times.push_back(values[0]);
        for (std::size_t c = 1; c < values.size(); ++c) {
            double v = values[c];
            if (!in_degrees && !table.columns[c - 1].translation) v *= 180 / pi;
            table.columns[c - 1].values.push_back(v);
        }
    }
    if (d.size() > errors_before) return std::nullopt;
    if (rows && static_cast<std::size_t>(rows->value) != table.times.size())
        d.error("E407", file.span_of(rows->at),
                "the header says " + std::to_string(rows->value) + " rows, the table has " + std::to_string(table.times.size()));
    if (table.times.size() < 2) {
        d.error("E408", file.span_of(lines[label_line].text), "a motion needs at least 2 rows, the table has " +
                                                                   std::to_string(table.times.size()));
        return std::nullopt;
    }
    const double n = static_cast<double>(table.times.size() - 1);
    table.frame_time = (table.times.back() - table.times.front()) / n;
    // uniform sampling: find the row again to point at it
    std::size_t row = 0;
    for (std::size_t k = label_line + 1; k < lines.size(); ++k) {
        if (trim(lines[k].text).empty()) continue;
        const double expected = table.times.front() + static_cast<double>(row) * table.frame_time;
        if (std::abs(table.times[row] - expected) > table.frame_time / 2) {
            std::string_view t = fields(lines[k].text).at(0);
            d.error("E406", file.span_of(t),
                    "time " + std::string(t) + " is off the uniform sampling (step " + std::to_string(table.frame_time) +
                        " s, expected " + std::to_string(expected) + ")")
                .notes.push_back({"the analyzer needs one rate: resample the motion uniformly", std::nullopt});
            break;
        }
        ++row;
    }
    if (d.size() > errors_before) return std::nullopt;
    return table;
}

runtime::Motion mot_motion(const MotTable& table) {
    runtime::Motion m;
    m.skeleton.source = runtime::Skeleton::Source::bvh;
    runtime::Joint ground;
    ground.name = "ground";
    m.skeleton.joints.push_back(ground);
    for (const MotColumn& c : table.columns) {
        runtime::Joint j;
        j.name = c.label;
        j.parent = 0;
        j.channels = {c.translation ? runtime::ChannelType::Xposition : runtime::ChannelType::Xrotation};
        m.skeleton.joints.push_back(j);
    }
    m.clip.frame_time = table.frame_time;
    m.clip.frames = table.times.size();
    m.clip.channels = table.columns.size();
    m.clip.values.resize(m.clip.frames * m.clip.channels);
    for (std::size_t f = 0; f < m.clip.frames; ++f)
        for (std::size_t c = 0; c < m.clip.channels; ++c) m.clip.at(f, c) = table.columns[c].values[f];
    return m;
}

}  // namespace hal::measures
