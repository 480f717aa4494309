#include "corpus/corpus.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "runtime/acclaim.hpp"

namespace hal::corpus {

std::filesystem::path dir() {
    if (const char* env = std::getenv("HAL_MOCAP_DIR")) return env;
    return HAL_MOCAP_DIR;
}

bool present() { return std::filesystem::exists(dir() / "MANIFEST.tsv"); }

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::span<const char* const> walks() {
    static const char* const trials[] = {"02_01", "05_01", "06_01", "07_01", "08_01", "10_04", "12_01",
                                         "16_15", "26_01", "27_01", "29_01", "32_01", "35_01", "37_01",
                                         "38_01", "39_01", "43_01", "46_01", "49_01", "55_04"};
    return trials;
}

std::optional<runtime::Motion> load_acclaim(const std::filesystem::path& asf, const std::filesystem::path& amc) {
    Diagnostics d;
    std::optional<runtime::Skeleton> skeleton = runtime::read_asf(SourceFile(asf.string(), read_text(asf)), d);
    if (!skeleton) return std::nullopt;
    std::optional<runtime::Clip> clip = runtime::read_amc(SourceFile(amc.string(), read_text(amc)), *skeleton, d);
    if (!clip) return std::nullopt;
    return runtime::Motion{std::move(*skeleton), std::move(*clip)};
}

std::optional<runtime::Motion> load_cmu_trial(const std::string& trial) {
    std::string subject = trial.substr(0, trial.find('_'));
    std::filesystem::path folder = dir() / "cmu-amc" / subject;
    return load_acclaim(folder / (subject + ".asf"), folder / (trial + ".amc"));
}

}  // namespace hal::corpus
