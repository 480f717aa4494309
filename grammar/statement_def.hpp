// Rule definitions of the line grammar (see docs/notation.md for the EBNF).
// Rule names are what a syntax error says was expected.
#pragma once

#include "grammar/ast.hpp"
#include "grammar/ast_adapted.hpp"
#include "grammar/config.hpp"

namespace hal::grammar::rules {

using x3::alnum;
using x3::alpha;
using x3::char_;
using x3::digit;
using x3::lexeme;
using x3::lit;
using x3::no_case;
using x3::raw;

// A token's text is a view of the characters it matched.
auto const to_text = [](auto& ctx) {
    auto const& range = x3::_attr(ctx);
    x3::_val(ctx) = ast::Text(range.begin(), static_cast<std::size_t>(range.end() - range.begin()));
};
auto const set_number = [](auto& ctx) { x3::_val(ctx).number = x3::_attr(ctx); };
auto const set_unit = [](auto& ctx) { x3::_val(ctx).unit = x3::_attr(ctx); };
auto const set_value = [](auto& ctx) { x3::_val(ctx).value = x3::_attr(ctx); };
auto const set_word = [](auto& ctx) { x3::_val(ctx).word = x3::_attr(ctx); };

// ---- tokens ---------------------------------------------------------------

x3::rule<class keyword_class, ast::Text> const keyword = "a keyword";
x3::rule<class identifier_class, ast::Text> const identifier = "a name";
x3::rule<class string_class, ast::Text> const string_literal = "a string in double quotes";
x3::rule<class closing_quote_class> const closing_quote = "a closing '\"'";
x3::rule<class number_class, ast::Text> const number = "a number";
x3::rule<class unit_class, ast::Text> const unit = "a unit";
x3::rule<class letters_class, ast::Text> const kineteme = "a kineteme (B, G, R or Y)";
x3::rule<class word_class, ast::Text> const word = "a kineteme word (e.g. RYBG)";

auto const keyword_def = raw[lexeme[+(alnum | '_')]][to_text];
auto const identifier_def = raw[lexeme[(alpha | '_') >> *(alnum | char_("_-"))]][to_text];
auto const closing_quote_def = lit('"');
auto const string_literal_def =
    raw[lexeme['"' >> *(('\\' >> char_) | ~char_("\"\\")) > closing_quote]][to_text];

auto const mantissa = (+digit >> -('.' >> *digit)) | ('.' >> +digit);
auto const exponent = char_("eE") >> -char_("+-") >> +digit;
auto const special = no_case[lit("infinity") | lit("inf") | lit("nan")];
auto const number_def = raw[lexeme[-char_("+-") >> ((mantissa >> -exponent) | special)]][to_text];
auto const unit_def = raw[lexeme[+alpha]][to_text];
auto const kineteme_def = raw[lexeme[+alpha]][to_text];
auto const word_def = raw[lexeme[+alpha]][to_text];

// ---- quantities: a number and, touching it, an optional unit ---------------

x3::rule<class duration_class, ast::Quantity> const duration = "a duration (e.g. 12f or 0.1s)";
x3::rule<class displacement_class, ast::Quantity> const displacement =
    "a signed displacement (e.g. +3.2)";
x3::rule<class value_class, ast::Quantity> const value = "a value (e.g. -12.5)";
x3::rule<class rate_value_class, ast::Quantity> const rate_value = "a frame rate (e.g. 120)";
x3::rule<class version_value_class, ast::Quantity> const version_value =
    "a notation version (e.g. 1)";

auto const quantity = lexeme[number[set_number] >> -unit[set_unit]];
auto const duration_def = quantity;
auto const displacement_def = quantity;
auto const value_def = quantity;
auto const rate_value_def = quantity;
auto const version_value_def = quantity;

// ---- atoms and tracks -------------------------------------------------------

x3::rule<class atom_class, ast::Atom> const atom = "an atom (e.g. G 14f +3.2)";
x3::rule<class atom_list_class, std::vector<ast::Atom>> const atom_list = "atoms";
x3::rule<class joint_class, ast::Text> const joint = "a joint name";
x3::rule<class channel_class, ast::Text> const channel = "a channel name (e.g. Xrotation or rx)";
x3::rule<class track_name_class, ast::TrackName> const track_name =
    "a track name (joint.channel)";
x3::rule<class bar_class> const bar = "'|' after the initial value";
x3::rule<class constant_body_class, ast::ConstantBody> const constant_body = "'= value'";
x3::rule<class word_body_class, ast::WordBody> const word_body = "': WORD'";
x3::rule<class atoms_body_class, ast::AtomsBody> const atoms_body = "'INITIAL | atoms'";
x3::rule<class track_body_class, ast::TrackBody> const track_body =
    "'= value', ': WORD' or 'INITIAL | atoms'";
x3::rule<class track_class, ast::TrackLine> const track = "a track";

// A hold is "H DURATION"; a displacement after it is read so that the
// checker can say a hold has none.
x3::rule<class hold_letter_class, ast::Text> const hold_letter = "a hold (H)";
x3::rule<class hold_atom_class, ast::Atom> const hold_atom = "a hold (e.g. H 30f)";
x3::rule<class move_atom_class, ast::Atom> const move_atom = "an atom (e.g. G 14f +3.2)";
auto const hold_letter_def = raw[lexeme[lit('H') >> !(alnum | '_')]][to_text];
auto const hold_atom_def = (hold_letter > duration) >> -displacement;
auto const move_atom_def = kineteme > duration > displacement;
auto const atom_def = hold_atom | move_atom;
auto const atom_list_def = *atom;
auto const joint_def = string_literal | identifier;
auto const channel_def = raw[lexeme[alpha >> *alnum]][to_text];
auto const track_name_def = lexeme[joint >> '.' > channel];
auto const bar_def = lit('|');
auto const constant_body_def = (lit('=') > value)[set_value];
auto const word_body_def = (lit(':') > word)[set_word];
auto const atoms_body_def = (value > bar) >> atom_list;
auto const track_body_def = constant_body | word_body | atoms_body;
auto const track_def = track_name > track_body;

// ---- header and structure ---------------------------------------------------

x3::rule<class version_line_class, ast::VersionLine> const version_line = "'hal VERSION'";
x3::rule<class rate_line_class, ast::RateLine> const rate_line = "'rate FPS'";
x3::rule<class skeleton_line_class, ast::SkeletonLine> const skeleton_line = "'skeleton \"PATH\"'";
x3::rule<class meta_key_class, ast::Text> const meta_key = "a metadata key (e.g. subject)";
x3::rule<class meta_line_class, ast::MetaLine> const meta_line = "'meta KEY \"TEXT\"'";
x3::rule<class action_name_class, ast::Text> const action_name = "an action name";
x3::rule<class action_line_class, ast::ActionLine> const action_line = "'action NAME'";

auto const version_line_def = keyword > version_value;
auto const rate_line_def = keyword > rate_value;
auto const skeleton_line_def = keyword > string_literal;
auto const meta_key_def = identifier;
auto const meta_line_def = keyword > meta_key > string_literal;
auto const action_name_def = identifier;
auto const action_line_def = keyword > action_name;

// ---- notation 2: imports, pairs, durations, played parts ----------------------

x3::rule<class import_line_class, ast::ImportLine> const import_line = "'import \"PATH\"'";
x3::rule<class pair_line_class, ast::PairLine> const pair_line = "'pair LEFT RIGHT'";
x3::rule<class duration_line_class, ast::DurationLine> const duration_line = "'duration TIME'";
x3::rule<class word_token_class, ast::Text> const modifier_keyword =
    "a modifier (repeat, mirror, phase, speed, duration or amplitude)";
x3::rule<class on_keyword_class, ast::Text> const on_keyword = "'on'";
x3::rule<class modifier_class, ast::Modifier> const modifier = "a modifier";
x3::rule<class part_name_class, ast::Text> const part_name = "an action name, 'transition' or 'hold'";
x3::rule<class play_line_class, ast::PlayLine> const play_line = "'play ACTION'";

auto const import_line_def = keyword > string_literal;
auto const pair_line_def = keyword > joint > joint;
auto const duration_line_def = keyword > duration;
auto const modifier_keyword_def = raw[lexeme[alpha >> *(alnum | '_')]][to_text];
auto const on_keyword_def = raw[lexeme[lit("on") >> !(alnum | '_')]][to_text];
auto const modifier_def = modifier_keyword >> -value >> -on_keyword >> *track_name;
auto const part_name_def = identifier;
auto const play_line_def = (keyword > part_name) >> -duration >> *modifier;

BOOST_SPIRIT_DEFINE(keyword, identifier, string_literal, closing_quote, number, unit, kineteme,
                    word, duration, displacement, value, rate_value, version_value, atom,
                    atom_list, joint, channel, track_name, bar, constant_body, word_body,
                    atoms_body, track_body, track, version_line, rate_line, skeleton_line,
                    meta_key, meta_line, action_name, action_line, hold_letter, hold_atom, move_atom,
                    import_line, pair_line, duration_line, modifier_keyword, on_keyword, modifier, part_name,
                    play_line)

}  // namespace hal::grammar::rules
