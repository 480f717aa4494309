// The corpus sets the reproducibility and selectivity tests read
// (../shared/mocap/README.md): the walks of 20 CMU subjects, subject 16's
// actions, subject 08's walk manners (BVH), the OpenSim gait file.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "runtime/acclaim.hpp"
#include "runtime/bvh.hpp"
#include "corpus/corpus.hpp"
#include "tests/unit/corpus.hpp"
#include "tests/unit/test_support.hpp"

namespace hal::test {

// cmu-amc/SS/SS_TT.amc with its SS.asf.
inline runtime::Motion load_amc_trial(const std::string& trial) {
    std::string subject = trial.substr(0, trial.find('_'));
    std::filesystem::path dir = corpus_dir() / "cmu-amc" / subject;
    Diagnostics d;
    std::optional<runtime::Skeleton> skeleton = runtime::read_asf(SourceFile("asf", read_text(dir / (subject + ".asf"))), d);
    EXPECT_TRUE(skeleton) << trial;
    if (!skeleton) return {};
    std::optional<runtime::Clip> clip = runtime::read_amc(SourceFile("amc", read_text(dir / (trial + ".amc"))), *skeleton, d);
    EXPECT_TRUE(clip) << trial;
    if (!clip) return {};
    return {*skeleton, *clip};
}

// cmu-bvh/daz-friendly/SS/SS_TT.bvh without its first frame: these files
// add a T-pose before the capture's first frame (../shared/mocap/README.md).
inline runtime::Motion load_daz_bvh_trial(const std::string& trial) {
    std::string subject = trial.substr(0, trial.find('_'));
    std::filesystem::path path = corpus_dir() / "cmu-bvh" / "daz-friendly" / subject / (trial + ".bvh");
    Diagnostics d;
    std::optional<runtime::Motion> m = runtime::read_bvh(SourceFile(path.string(), read_text(path)), d);
    EXPECT_TRUE(m) << trial;
    if (!m) return {};
    runtime::Clip& c = m->clip;
    c.values.erase(c.values.begin(), c.values.begin() + static_cast<std::ptrdiff_t>(c.channels));
    --c.frames;
    return *m;
}

}  // namespace hal::test
