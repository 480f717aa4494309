#include "cli/json_output.hpp"

#include <cmath>
#include <cstdint>
#include <iostream>

#include "diagnostics/json.hpp"

namespace hal::cli {
namespace {

// Whole numbers below 2^53 as integers, values that are not finite as null
// (see the header); everything else as it is. "Shortest" is nlohmann-json's
// (Grisu2): fmt's shortest form but, rarely, one digit more — 1 number of the
// 11,000 in compress-bench's report on tests/cli/captures/swing.bvh
// (0.0064631691660516424 for 0.006463169166051642); it reads back the same.
Json numbers_as_written(const Json& value) {
    if (value.is_number_float()) {
        const double v = value.get<double>();
        if (!std::isfinite(v)) return nullptr;
        if (v == std::trunc(v) && std::fabs(v) < 9007199254740992.0) return static_cast<std::int64_t>(v);
        return value;
    }
    if (value.is_array()) {
        Json out = Json::array();
        for (const Json& item : value) out.push_back(numbers_as_written(item));
        return out;
    }
    if (value.is_object()) {
        Json out = Json::object();
        for (auto it = value.begin(); it != value.end(); ++it) out[it.key()] = numbers_as_written(it.value());
        return out;
    }
    return value;
}

}  // namespace

std::string json_text(const Json& document) { return dump_json(numbers_as_written(document)) + '\n'; }

void print_json(const Json& document) { std::cout << json_text(document); }

Json file_problems_json(const std::string& file, const std::vector<Json>& problems) {
    return {{"file", file}, {"errors", problems.size()}, {"diagnostics", problems}};
}

void add_problems(Json& report, const std::vector<Json>& problems) {
    report["errors"] = problems.size();
    report["diagnostics"] = problems;
}

}  // namespace hal::cli
