// Fusion adaptation of the AST nodes the X3 rules fill by sequence.
// Comments are not listed: the parser driver sets them after the rule.
#pragma once

#include <boost/fusion/include/adapt_struct.hpp>
#include <boost/spirit/home/x3/support/traits/container_traits.hpp>

#include "grammar/ast.hpp"

BOOST_FUSION_ADAPT_STRUCT(hal::ast::Atom, kineteme, duration, displacement)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::TrackName, joint, channel)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::AtomsBody, initial, atoms)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::TrackLine, name, body)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::VersionLine, keyword, version)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::RateLine, keyword, rate)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::SkeletonLine, keyword, path)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::MetaLine, keyword, key, value)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::ActionLine, keyword, name)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::ImportLine, keyword, path)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::PairLine, keyword, left, right)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::DurationLine, keyword, duration)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::Modifier, keyword, value, on, tracks)
BOOST_FUSION_ADAPT_STRUCT(hal::ast::PlayLine, keyword, name, duration, modifiers)

// ast::Text is a token, not a container of characters: X3 must assign it
// whole (the rules build it with raw[] and a semantic action).
namespace boost::spirit::x3::traits::detail {
template <>
struct is_container_impl<hal::ast::Text, void> : mpl::false_ {};
}  // namespace boost::spirit::x3::traits::detail
