#include "grammar/ast.hpp"

#include <string>

namespace hal::ast {

std::vector<const Atom*> atoms_of(const Track& track) {
    std::vector<const Atom*> result;
    if (auto* body = boost::get<AtomsBody>(&track.head.body.get()))
        for (const Atom& a : body->atoms) result.push_back(&a);
    for (const Continuation& c : track.continuations)
        for (const Atom& a : c.atoms) result.push_back(&a);
    return result;
}

std::string unquote(Text literal) {
    std::string out;
    if (literal.size() < 2) return out;
    for (std::size_t i = 1; i + 1 < literal.size(); ++i) {
        if (literal[i] == '\\' && i + 2 < literal.size()) ++i;
        out += literal[i];
    }
    return out;
}

}  // namespace hal::ast
