// Types shared by the grammar's rules: the iterator and the skipper. Lines
// are parsed from a contiguous buffer; blanks (space, tab) separate tokens.
#pragma once

#include <boost/spirit/home/x3.hpp>

namespace hal::grammar {

namespace x3 = boost::spirit::x3;

using iterator_type = const char*;
using skipper_type = x3::blank_type;
using context_type = x3::phrase_parse_context<skipper_type>::type;

}  // namespace hal::grammar
