// The motion-capture corpus (../shared/mocap, or $HAL_MOCAP_DIR): read, never copied.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace hal::test {

inline std::filesystem::path corpus_dir() {
    if (const char* env = std::getenv("HAL_MOCAP_DIR")) return env;
    return HAL_MOCAP_DIR;
}

}  // namespace hal::test

// Skips the test, saying where the corpus was looked for, when it is absent.
#define HAL_REQUIRE_CORPUS()                                                              \
    if (!std::filesystem::exists(hal::test::corpus_dir() / "MANIFEST.tsv"))              \
    GTEST_SKIP() << "motion-capture corpus not found at " << hal::test::corpus_dir()     \
                 << " (set HAL_MOCAP_DIR)"
