// Batches of captures: which files the inputs name (folders searched
// recursively), where each one's script goes, and running jobs on threads.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hal::cli {

struct BatchFile {
    std::string input;   // as given, or as found under a folder given
    std::string output;  // the script to write
};

// The paths of a list file: one per line, blanks at both ends ignored, blank
// lines and lines starting with '#' skipped. On failure returns nullopt with
// `error` set.
std::optional<std::vector<std::string>> read_path_list(const std::string& list, std::string& error);

// `inputs`, then the paths of the list file `list` (none when it is empty).
// On failure (the list cannot be read) returns nullopt with `error` set.
std::optional<std::vector<std::string>> inputs_and_list(const std::vector<std::string>& inputs, const std::string& list,
                                                        std::string& error);

// Every capture the inputs name, with its output under `output_folder`: a
// folder is searched recursively for .bvh and .amc files (any letter case,
// sorted by path), each written to the same relative path in
// `output_folder` with the extension .hal; a file (or anything that is not a
// folder) goes to `output_folder`/STEM.hal. Returns nullopt with `error` set
// when a folder cannot be searched or two inputs would write one script.
std::optional<std::vector<BatchFile>> plan_batch(const std::vector<std::string>& inputs,
                                                 const std::string& output_folder, std::string& error);

// Runs work(0) ... work(count - 1) on up to `threads` threads (at least one),
// each index once, and returns when all have returned. `work` must not throw.
void run_parallel(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& work);

}  // namespace hal::cli
