// Helpers of the codec tests: text <-> checked script, bytes as spans, the
// flat part of a script, and random notation-2 scripts (holds, stated
// durations).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "diagnostics/render.hpp"
#include "grammar/checker.hpp"
#include "grammar/script_writer.hpp"

namespace hal::test {

// The checked script of `text`; fails the test (and returns nullopt) when it does not check.
inline std::optional<checked::Script> checked_text(const std::string& text) {
    SourceFile file("test.hal", text);
    Diagnostics d;
    std::optional<checked::Script> s = parse_and_check(file, d);
    std::ostringstream report;
    for (const Diagnostic& x : d.sorted()) render_text(report, file, x);
    EXPECT_TRUE(s) << report.str() << text;
    return s;
}

// What the checker says about the text of `script`: "" when it checks.
inline std::string checker_report(const checked::Script& script) {
    std::string text = write_script(script);
    SourceFile file("decoded.hal", text);
    Diagnostics d;
    std::optional<checked::Script> s = parse_and_check(file, d);
    std::ostringstream report;
    for (const Diagnostic& x : d.sorted()) render_text(report, file, x);
    if (!s && report.str().empty()) return "rejected";
    return report.str();
}

// The script with its flat actions only (what the codec stores), or nullopt
// when it has none: the examples that play other actions keep the ones they
// define with tracks (walk.hal's left_leg and posture, squat.hal's squat).
inline std::optional<checked::Script> flat_actions(const checked::Script& script) {
    checked::Script out = script;
    out.actions.clear();
    out.imports.clear();
    out.pairs.clear();
    for (const checked::Action& a : script.actions)
        if (a.is_flat()) out.actions.push_back(a);
    if (out.actions.empty()) return std::nullopt;
    return out;
}

// Random valid notation-2 scripts: quantitative tracks whose words follow all
// ten transitions (holds after G and Y, B or R after a hold, holds first and
// last), qualitative words with holds, constant tracks, actions with a
// stated duration that agrees with their tracks (in frames or seconds), and
// poses (constant and qualitative tracks only) held for a stated duration.
class RandomHoldScript {
public:
    explicit RandomHoldScript(unsigned seed) : rng_(seed) {}

    std::string next() {
        static const int rates[] = {120, 30, 100, 24};
        rate_ = rates[pick(0, 3)];
        std::string s = "hal 2\nrate " + std::to_string(rate_) + "\n";
        int actions = pick(1, 3);
        for (int a = 0; a < actions; ++a) {
            s += "action a" + std::to_string(a) + "\n";
            bool pose = pick(0, 3) == 0;
            int total = pick(4, 160);
            if (pose) {
                if (coin()) s += "  duration " + pose_duration() + "\n";
            } else if (pick(0, 2) == 0) {
                s += "  duration " + (total % rate_ == 0 && coin() ? std::to_string(total / rate_) + "s"
                                                                  : std::to_string(total) + "f") + "\n";
            }
            int tracks = pick(1, 5);
            for (int t = 0; t < tracks; ++t) {
                std::string name = "  j" + std::to_string(t) + "." + (t % 3 == 2 ? "tx" : "rx");
                int form = pose ? pick(0, 1) : (t == 0 ? 2 : pick(0, 4));
                if (form == 0) s += name + " = " + number(40, true) + "\n";
                else if (form == 1) s += name + " : " + word(pick(1, 12)) + "\n";
                else s += name + " " + number(40, true) + " |" + atoms(total) + "\n";
            }
            s += "end\n";
        }
        return s;
    }

private:
    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    bool coin() { return pick(0, 1) == 1; }

    std::string number(int whole_max, bool any_sign) {
        std::string n = std::to_string(pick(any_sign ? 0 : 1, whole_max));
        if (coin()) n += "." + std::to_string(pick(1, 999));
        return (any_sign && coin() ? "-" : "") + n;
    }
    std::string pose_duration() {
        switch (pick(0, 3)) {
            case 0: return std::to_string(pick(1, 500)) + "f";
            case 1: return std::to_string(pick(1, 20)) + "." + std::to_string(pick(1, 99)) + "s";  // often between frames
            case 2: return std::to_string(pick(1, 3000)) + "ms";
            default: return "0.001s";  // below one frame
        }
    }

    // The kinetemes allowed after k (notation 2's ten transitions).
    static std::vector<char> successors(char k) {
        switch (k) {
            case 'B': return {'G'};
            case 'R': return {'Y'};
            case 'G': return {'R', 'B', 'H'};
            case 'Y': return {'B', 'R', 'H'};
            default: return {'B', 'R'};  // after H
        }
    }
    char first() { return "BGRYH"[pick(0, 4)]; }
    char after(char k) {
        std::vector<char> next = successors(k);
        // holds about one time in three where they may come
        if (next.size() == 3 && pick(0, 2) == 0) return 'H';
        return next[static_cast<std::size_t>(pick(0, next.size() == 3 ? 1 : static_cast<int>(next.size()) - 1))];
    }
    std::string word(int n) {
        std::string w(1, first());
        while (static_cast<int>(w.size()) < n) w += after(w.back());
        return w;
    }
    std::string atoms(int total) {
        std::string s;
        char k = first();
        for (int left = total; left > 0; k = after(k)) {
            int frames = left <= 3 ? left : pick(1, std::min(left, 40));
            left -= frames;
            if (k == 'H') {
                s += " H " + std::to_string(frames) + "f";
                continue;
            }
            bool rises = k == 'B' || k == 'G';
            s += std::string(" ") + k + " " + std::to_string(frames) + "f " + (rises ? "+" : "-") + number(30, false);
        }
        return s;
    }

    std::mt19937 rng_;
    int rate_ = 120;
};

}  // namespace hal::test
