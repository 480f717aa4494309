#include "grammar/statement.hpp"

#include "grammar/statement_def.hpp"

namespace hal::grammar {
namespace {

template <class Rule, class Attribute>
Result run(const Rule& rule, const char*& first, const char* last, Attribute& out) {
    try {
        if (x3::phrase_parse(first, last, rule, x3::blank, out)) return std::nullopt;
        return SyntaxError{first, rule.name};
    } catch (const x3::expectation_failure<iterator_type>& failure) {
        return SyntaxError{failure.where(), failure.which()};
    }
}

}  // namespace

Result parse_version(const char*& f, const char* l, ast::VersionLine& o) { return run(rules::version_line, f, l, o); }
Result parse_rate(const char*& f, const char* l, ast::RateLine& o) { return run(rules::rate_line, f, l, o); }
Result parse_skeleton(const char*& f, const char* l, ast::SkeletonLine& o) { return run(rules::skeleton_line, f, l, o); }
Result parse_meta(const char*& f, const char* l, ast::MetaLine& o) { return run(rules::meta_line, f, l, o); }
Result parse_action(const char*& f, const char* l, ast::ActionLine& o) { return run(rules::action_line, f, l, o); }
Result parse_track(const char*& f, const char* l, ast::TrackLine& o) { return run(rules::track, f, l, o); }
Result parse_import(const char*& f, const char* l, ast::ImportLine& o) { return run(rules::import_line, f, l, o); }
Result parse_pair(const char*& f, const char* l, ast::PairLine& o) { return run(rules::pair_line, f, l, o); }
Result parse_duration(const char*& f, const char* l, ast::DurationLine& o) { return run(rules::duration_line, f, l, o); }
Result parse_play(const char*& f, const char* l, ast::PlayLine& o) { return run(rules::play_line, f, l, o); }
Result parse_atoms(const char*& f, const char* l, std::vector<ast::Atom>& o) { return run(rules::atom_list, f, l, o); }

}  // namespace hal::grammar
