#include "measures/reproducibility.hpp"

#include <fmt/format.h>

#include <map>

#include "analyzer/cyclic_word.hpp"

namespace hal::measures {

DofReproducibility reproducibility(std::span<const std::string> words, Phase phase) {
    DofReproducibility r;
    std::map<std::string, std::size_t> counts;  // ordered: 'B' < 'G' < 'R' < 'Y', "" first
    for (const std::string& w : words) ++counts[phase == Phase::as_cut ? w : analyzer::cycle_unit(w, w.size())];
    r.performers = words.size();
    r.distinct = counts.size();
    for (const auto& [word, count] : counts) {
        if (count > r.count) {
            r.word = word;
            r.count = count;
            r.tie = false;
        } else if (count == r.count) {
            r.tie = true;
        }
    }
    r.fraction = r.performers ? static_cast<double>(r.count) / static_cast<double>(r.performers) : 0;
    return r;
}

ReproducibilityTable reproducibility_table(std::span<const PerformanceDescription> performances) {
    ReproducibilityTable table;
    for (const PerformanceDescription& p : performances) table.performers.push_back(p.name);
    if (performances.empty()) return table;
    for (const std::string& dof : performances[0].dofs) {
        ReproducibilityRow row;
        row.dof = dof;
        std::vector<std::string> words, names;
        for (const PerformanceDescription& p : performances) {
            int i = p.find(dof);
            if (i < 0) continue;
            const CycleCut& cut = p.cuts[static_cast<std::size_t>(i)];
            words.push_back(cut.word());
            names.push_back(p.name);
            if (cut.partial) ++row.partial;
        }
        row.as_cut = reproducibility(words, Phase::as_cut);
        row.any_rotation = reproducibility(words, Phase::any_rotation);
        for (std::size_t k = 0; k < words.size(); ++k)
            if (words[k] != row.as_cut.word) row.others.push_back(names[k] + " " + (words[k].empty() ? "-" : words[k]));
        table.rows.push_back(std::move(row));
    }
    return table;
}

ReproducibilityTable measure_reproducibility(std::span<const NamedMotion> motions, const DescribeOptions& options,
                                             std::vector<std::string>& problems) {
    std::vector<PerformanceDescription> described;
    for (const NamedMotion& m : motions) {
        std::string error;
        std::optional<PerformanceDescription> p = describe(*m.motion, m.name, options, error);
        if (p) described.push_back(std::move(*p));
        else problems.push_back(m.name + ": " + error);
    }
    return reproducibility_table(described);
}

std::string format_markdown(const ReproducibilityTable& table) {
    std::string out = fmt::format("{} performers: {}\n\n", table.performers.size(), fmt::join(table.performers, ", "));
    out += "| DOF | most common cycle word | performers | reproducibility | up to rotation | reproducibility up to rotation | the others |\n";
    out += "|---|---|---|---|---|---|---|\n";
    auto word = [](const DofReproducibility& r) {
        return (r.word.empty() ? std::string("(constant)") : r.word) + (r.tie ? " (tie)" : "");
    };
    for (const ReproducibilityRow& r : table.rows)
        out += fmt::format("| {} | {} | {} of {} | {:.3f} | {} ({} of {}) | {:.3f} | {} |\n", r.dof, word(r.as_cut), r.as_cut.count,
                           r.as_cut.performers, r.as_cut.fraction, word(r.any_rotation), r.any_rotation.count,
                           r.any_rotation.performers, r.any_rotation.fraction, fmt::join(r.others, ", "));
    return out;
}

}  // namespace hal::measures
