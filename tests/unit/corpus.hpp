// The motion-capture corpus (../shared/mocap, or $HAL_MOCAP_DIR): read, never copied.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>

#include "corpus/corpus.hpp"

namespace hal::test {

inline std::filesystem::path corpus_dir() { return corpus::dir(); }

}  // namespace hal::test

// Skips the test, saying where the corpus was looked for, when it is absent.
#define HAL_REQUIRE_CORPUS()                                                              \
    if (!hal::corpus::present())                                                         \
    GTEST_SKIP() << "motion-capture corpus not found at " << hal::test::corpus_dir()     \
                 << " (set HAL_MOCAP_DIR)"
