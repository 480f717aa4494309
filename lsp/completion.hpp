// textDocument/completion: what may be written at a position, from the
// text of its line (and, for continuation lines, the lines above), so that
// it works on a document that does not parse:
//   - the first word of a line: the keywords of the header (outside an
//     action) or of an action body (inside one) and the skeleton's joints;
//     after "JOINT." that joint's channels;
//   - after "play" or "then": the actions in scope, "transition" and "hold";
//   - where an atom's kineteme goes (after '|', or after a whole atom): the
//     kinetemes that may follow the previous atom's by the transition rules
//     (grammar/kineteme.hpp: after G, B and R and never Y; H only under
//     "hal 2"), every kineteme for the first atom;
//   - in a qualitative word (": RYB"): the word extended by each letter that
//     may follow its last.
// Nothing inside comments, strings, or where a number goes.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "grammar/skeleton_check.hpp"
#include "lsp/documents.hpp"

namespace hal::lsp {

// LSP CompletionItem objects (label, kind, detail). `skeleton` may be null
// (none declared, or it does not read).
nlohmann::json completion_items(std::string_view text, Position at, const SkeletonChannels* skeleton,
                                const std::vector<std::string>& actions);

}  // namespace hal::lsp
