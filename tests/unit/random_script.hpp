// A generator of random *valid* scripts with random layout (blanks, tabs,
// comments, blank lines, continuation lines), for property tests.
#pragma once

#include <random>
#include <string>

namespace hal::test {

class RandomScript {
public:
    explicit RandomScript(unsigned seed) : rng_(seed) {}

    std::string next() {
        std::string s;
        maybe_comment_lines(s);
        s += "hal" + gap() + "1" + tail();
        s += "rate" + gap() + "120" + tail();
        if (coin()) s += "skeleton" + gap() + "\"s.bvh\"" + tail();
        if (coin()) s += "meta" + gap() + "subject" + gap() + "\"x # not a comment\"" + tail();
        int actions = pick(1, 3);
        for (int a = 0; a < actions; ++a) {
            blank_lines(s);
            s += "action" + gap() + "a" + std::to_string(a) + tail();
            int total = pick(8, 200);
            int tracks = pick(1, 6);
            for (int t = 0; t < tracks; ++t) {
                blank_lines(s);
                maybe_comment_lines(s);
                track(s, "j" + std::to_string(t), total);
            }
            s += indent() + "end" + tail();
        }
        blank_lines(s);
        return s;
    }

private:
    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    bool coin() { return pick(0, 1) == 1; }
    std::string gap() { return coin() ? " " : (coin() ? "\t" : "   "); }
    std::string indent() { return coin() ? "  " : (coin() ? "" : "\t"); }
    std::string tail() { return (pick(0, 3) == 0 ? gap() + "# note " + std::to_string(pick(0, 99)) : "") + (pick(0, 5) == 0 ? "\r\n" : "\n"); }
    void blank_lines(std::string& s) { for (int i = pick(0, 2); i > 0; --i) s += (coin() ? "" : "  ") + std::string("\n"); }
    void maybe_comment_lines(std::string& s) { if (pick(0, 3) == 0) s += indent() + "# a comment line\n"; }

    std::string number(int whole_max) {
        std::string n = std::to_string(pick(0, whole_max));
        if (coin()) n += "." + std::to_string(pick(1, 99));
        return n;
    }

    void track(std::string& s, const std::string& joint, int total) {
        static const char* channels[] = {"rx", "ry", "Xrotation", "Zrotation", "tx", "Yposition"};
        std::string name = joint + "." + channels[pick(0, 5)];
        int form = pick(0, 5);
        if (form == 0) {
            s += indent() + name + gap() + "=" + gap() + (coin() ? "-" : "") + number(90) + tail();
            return;
        }
        const char letters[] = {'B', 'G', 'R', 'Y'};
        // successors[k] are the two kinetemes allowed after letters[k]
        const int successors[4][2] = {{1, 1}, {0, 2}, {3, 3}, {2, 0}};
        int k = pick(0, 3);
        if (form == 1) {
            std::string word;
            for (int i = pick(1, 12); i > 0; --i, k = successors[k][pick(0, 1)]) word += letters[k];
            s += indent() + name + gap() + ":" + gap() + word + tail();
            return;
        }
        s += indent() + name + gap() + (coin() ? "+" : "-") + number(45) + gap() + "|";
        int left = total;
        int on_line = 0;
        while (left > 0) {
            int frames = left <= 3 ? left : pick(1, std::min(left, 40));
            left -= frames;
            bool rises = letters[k] == 'B' || letters[k] == 'G';
            s += gap() + letters[k] + gap() + std::to_string(frames) + "f" + gap() + (rises ? "+" : "-") + number(30);
            if (s.back() == '0' && s[s.size() - 2] == '+') s += "1";  // never +0 / -0
            if (s.back() == '0' && s[s.size() - 2] == '-') s += "1";
            k = successors[k][pick(0, 1)];
            if (left > 0 && ++on_line >= 4 && pick(0, 2) == 0) {
                s += tail();
                if (pick(0, 3) == 0) s += "    # between continuation lines\n";
                s += indent() + "  |";
                on_line = 0;
            }
        }
        s += tail();
    }

    std::mt19937 rng_;
};

}  // namespace hal::test
