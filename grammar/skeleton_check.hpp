// A script's tracks against its declared skeleton: every track names a joint
// of the skeleton and one of that joint's channels (E034, E035), and a
// skeleton that cannot be read is reported at the `skeleton` line (E036).
// The grammar does not read skeleton files: the caller (the CLI, through
// the runtime) does, and hands over what the check needs.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "grammar/ast.hpp"

namespace hal {

// Joint name → its channel names, in the skeleton's own naming (BVH
// "Xrotation", ASF "rx").
using SkeletonChannels = std::map<std::string, std::vector<std::string>, std::less<>>;

// The `skeleton` line of a script, if it has one.
const ast::SkeletonLine* skeleton_line(const ast::Script& script);

// `skeleton_name` names the skeleton in messages; empty: the script's own
// skeleton line (an imported script is checked against its importer's).
void check_tracks_against(const ast::Script& script, const SourceFile& file,
                          const SkeletonChannels& skeleton, Diagnostics& diagnostics,
                          const std::string& skeleton_name = {});

// E036 at the script's `skeleton` line: the file it names cannot be used.
void skeleton_unusable(const ast::SkeletonLine& line, const SourceFile& file, const std::string& why,
                       Diagnostics& diagnostics);

}  // namespace hal
