// The shared motion-capture corpus (../shared/mocap, or $HAL_MOCAP_DIR): read
// where it is, never copied; and the sets its README names.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "runtime/clip.hpp"

namespace hal::corpus {

// $HAL_MOCAP_DIR when set, else the folder the build was configured with
// (CMake's HAL_MOCAP_DIR, ../shared/mocap by default).
std::filesystem::path dir();

// True when dir() holds the corpus (its MANIFEST.tsv).
bool present();

// A file's bytes; empty when it cannot be read.
std::string read_text(const std::filesystem::path& path);

// The 20 CMU walks of the README's "Useful sets": trial names, "02_01".
std::span<const char* const> walks();

// An ASF and one of its AMCs (at the AMC reader's default 120 fps), or
// nullopt when either is missing or does not read.
std::optional<runtime::Motion> load_acclaim(const std::filesystem::path& asf, const std::filesystem::path& amc);

// cmu-amc/SS/SS_TT.amc with cmu-amc/SS/SS.asf under dir(), for a trial "SS_TT".
std::optional<runtime::Motion> load_cmu_trial(const std::string& trial);

}  // namespace hal::corpus
