// The X3 grammar of one line of a .hal file, exposed as one function per
// statement kind. The parser driver (parser.cpp) splits the file into lines,
// picks the statement by the line's first word, and assembles the Script.
//
// Contract of every parse_*: `first` points at the statement's first
// non-blank character, `last` at the end of its line (no line break). On
// success it returns nullopt and leaves `first` after the statement and any
// blanks that follow; on failure it returns where parsing stopped and what was
// expected there.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grammar/ast.hpp"

namespace hal::grammar {

struct SyntaxError {
    const char* where;
    std::string expected;  // e.g. "a duration (e.g. 12f or 0.1s)"
};

using Result = std::optional<SyntaxError>;

Result parse_version(const char*& first, const char* last, ast::VersionLine& out);
Result parse_rate(const char*& first, const char* last, ast::RateLine& out);
Result parse_skeleton(const char*& first, const char* last, ast::SkeletonLine& out);
Result parse_meta(const char*& first, const char* last, ast::MetaLine& out);
Result parse_action(const char*& first, const char* last, ast::ActionLine& out);
Result parse_track(const char*& first, const char* last, ast::TrackLine& out);
Result parse_import(const char*& first, const char* last, ast::ImportLine& out);
Result parse_pair(const char*& first, const char* last, ast::PairLine& out);
Result parse_duration(const char*& first, const char* last, ast::DurationLine& out);
Result parse_play(const char*& first, const char* last, ast::PlayLine& out);
// The atoms after a continuation line's '|'.
Result parse_atoms(const char*& first, const char* last, std::vector<ast::Atom>& out);

}  // namespace hal::grammar
