// Every ASF and AMC of the motion-capture corpus (cmu-amc/<subject>/,
// hdm05/<actor>/; an AMC's skeleton is the ASF in its folder) reads without
// a diagnostic, with the bone and frame counts MANIFEST.tsv states, and
// survives write_amc → read_amc within half a millionth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "diagnostics/render.hpp"
#include "runtime/acclaim.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::runtime {
namespace {

namespace fs = std::filesystem;

struct ManifestRow {
    std::string format;  // ASF or AMC
    std::string frame_count;
    std::string notes;  // validation_notes: "bones=30 angle deg", "frames 1..343; 29 bone-lines/frame; ..."
};

std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, sep)) out.push_back(field);
    if (!line.empty() && line.back() == sep) out.emplace_back();
    return out;
}

// The manifest's ASF and AMC rows, by local path.
std::map<std::string, ManifestRow> acclaim_manifest() {
    std::istringstream in(test::read_text(test::corpus_dir() / "MANIFEST.tsv"));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header = split(line, '\t');
    auto column = [&](const std::string& name) {
        auto it = std::find(header.begin(), header.end(), name);
        EXPECT_NE(it, header.end()) << name;
        return static_cast<std::size_t>(it - header.begin());
    };
    std::size_t path = column("local_path"), format = column("format"), frames = column("frame_count"),
                notes = column("validation_notes");
    std::map<std::string, ManifestRow> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> f = split(line, '\t');
        if (f.size() <= notes) continue;
        if (f[format] == "ASF" || f[format] == "AMC") rows[f[path]] = {f[format], f[frames], f[notes]};
    }
    return rows;
}

// The number after `key` in `notes` ("bones=30" → 30 for "bones="), or -1.
long number_after(const std::string& notes, const std::string& key) {
    std::size_t at = notes.find(key);
    if (at == std::string::npos) return -1;
    return std::stol(notes.substr(at + key.size()));
}

std::vector<fs::path> corpus_files(const std::string& extension) {
    std::vector<fs::path> files;
    for (const char* folder : {"cmu-amc", "hdm05"})
        for (const auto& e : fs::recursive_directory_iterator(test::corpus_dir() / folder))
            if (e.path().extension() == extension) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::string corpus_path(const fs::path& p) { return fs::relative(p, test::corpus_dir()).generic_string(); }

std::string rendered(const SourceFile& file, const Diagnostics& d) {
    std::ostringstream out;
    for (const Diagnostic& x : d.sorted()) render_text(out, file, x);
    return out.str();
}

std::optional<Skeleton> read_skeleton(const fs::path& path) {
    SourceFile file(path.filename().string(), test::read_text(path));
    Diagnostics d;
    std::optional<Skeleton> s = read_asf(file, d);
    EXPECT_EQ(rendered(file, d), "");
    return s;
}

// The ASF in the folder of `amc`.
fs::path skeleton_of(const fs::path& amc) {
    for (const auto& e : fs::directory_iterator(amc.parent_path()))
        if (e.path().extension() == ".asf") return e.path();
    return {};
}

TEST(AcclaimCorpus, EveryAsfReadsWithTheManifestBoneCount) {
    HAL_REQUIRE_CORPUS();
    std::map<std::string, ManifestRow> manifest = acclaim_manifest();
    std::vector<fs::path> files = corpus_files(".asf");
    EXPECT_GE(files.size(), 27u);
    for (const fs::path& path : files) {
        SCOPED_TRACE(corpus_path(path));
        auto row = manifest.find(corpus_path(path));
        ASSERT_NE(row, manifest.end()) << "not in MANIFEST.tsv";
        std::optional<Skeleton> s = read_skeleton(path);
        ASSERT_TRUE(s);
        long bones = number_after(row->second.notes, "bones=");
        ASSERT_GT(bones, 0) << row->second.notes;
        EXPECT_EQ(s->joints.size(), static_cast<std::size_t>(bones) + 1);  // + the root
        EXPECT_EQ(s->source, Skeleton::Source::asf);
        EXPECT_DOUBLE_EQ(s->metres_per_unit, 0.0254 / 0.45);  // every corpus ASF says length 0.45
        for (std::size_t j = 1; j < s->joints.size(); ++j)
            EXPECT_LT(s->joints[j].parent, static_cast<int>(j));  // parents first
    }
}

TEST(AcclaimCorpus, EveryAmcReadsWithTheManifestFrameCount) {
    HAL_REQUIRE_CORPUS();
    std::map<std::string, ManifestRow> manifest = acclaim_manifest();
    std::vector<fs::path> files = corpus_files(".amc");
    EXPECT_GE(files.size(), 89u);
    for (const fs::path& path : files) {
        SCOPED_TRACE(corpus_path(path));
        auto row = manifest.find(corpus_path(path));
        ASSERT_NE(row, manifest.end()) << "not in MANIFEST.tsv";
        std::optional<Skeleton> s = read_skeleton(skeleton_of(path));
        ASSERT_TRUE(s);
        SourceFile file(path.filename().string(), test::read_text(path));
        Diagnostics d;
        std::optional<Clip> clip = read_amc(file, *s, d);
        EXPECT_EQ(rendered(file, d), "");
        ASSERT_TRUE(clip);
        EXPECT_EQ(clip->frames, std::stoul(row->second.frame_count));
        EXPECT_EQ(number_after(row->second.notes, "frames 1.."), static_cast<long>(clip->frames));
        long lines = number_after(row->second.notes, "; ");  // "; 29 bone-lines/frame"
        std::size_t with_dof = 0;
        for (const Joint& j : s->joints) with_dof += !j.channels.empty();
        EXPECT_EQ(static_cast<long>(with_dof), lines);
        EXPECT_EQ(clip->channels, s->channel_count());
        EXPECT_EQ(clip->values.size(), clip->frames * clip->channels);
        EXPECT_DOUBLE_EQ(clip->frame_time, 1.0 / 120);
    }
}

TEST(AcclaimCorpus, EveryAmcRoundTripsThroughWriteAmc) {
    HAL_REQUIRE_CORPUS();
    for (const fs::path& path : corpus_files(".amc")) {
        SCOPED_TRACE(corpus_path(path));
        std::optional<Skeleton> s = read_skeleton(skeleton_of(path));
        ASSERT_TRUE(s);
        SourceFile file(path.filename().string(), test::read_text(path));
        Diagnostics d;
        std::optional<Clip> clip = read_amc(file, *s, d);
        ASSERT_TRUE(clip);
        SourceFile written("written.amc", write_amc(*s, *clip));
        Diagnostics d2;
        std::optional<Clip> again = read_amc(written, *s, d2);
        EXPECT_EQ(rendered(written, d2), "");
        ASSERT_TRUE(again);
        ASSERT_EQ(again->frames, clip->frames);
        ASSERT_EQ(again->channels, clip->channels);
        double worst = 0;
        for (std::size_t i = 0; i < clip->values.size(); ++i)
            worst = std::max(worst, std::abs(again->values[i] - clip->values[i]));
        // 6 decimals, correctly rounded: at most half a millionth, plus the
        // double rounding of reading the decimal back
        EXPECT_LE(worst, 0.5e-6 + 1e-12);
    }
}

}  // namespace
}  // namespace hal::runtime
