// Fuzz target `mot`: any bytes as an OpenSim .mot / .sto table
// (measures/opensim_mot.hpp). Contract:
//   - read_mot returns normally; a table exactly when there is no
//     diagnostic, every diagnostic inside the file and renderable;
//   - a table read has one value per row in every column, times that
//     increase, and a finite positive frame_time;
//   - mot_motion gives one single-channel joint per column under `ground`
//     and a clip of rows × columns values.
#include <cmath>
#include <optional>

#include "fuzz/fuzz_support.hpp"
#include "measures/opensim_mot.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hal;
    SourceFile file("fuzz.mot", fuzz::text_of(data, size));
    Diagnostics diagnostics;
    std::optional<measures::MotTable> table = measures::read_mot(file, diagnostics);
    fuzz::require(table.has_value() == !diagnostics.has_errors(), "read_mot returns a table exactly when nothing is wrong");
    fuzz::require_renderable(file, diagnostics);
    if (!table) return 0;
    for (const measures::MotColumn& c : table->columns)
        fuzz::require(c.values.size() == table->times.size(), "one value per row in every column", c.label);
    for (std::size_t i = 1; i < table->times.size(); ++i)
        fuzz::require(table->times[i] > table->times[i - 1], "times increase");
    fuzz::require(std::isfinite(table->frame_time) && table->frame_time > 0, "a finite positive frame time",
                  std::to_string(table->frame_time));
    runtime::Motion motion = measures::mot_motion(*table);
    fuzz::require(motion.skeleton.joints.size() == table->columns.size() + 1, "one joint per column under ground");
    fuzz::require(motion.clip.channels == table->columns.size() && motion.clip.frames == table->times.size() &&
                      motion.clip.values.size() == motion.clip.frames * motion.clip.channels,
                  "a clip of rows x columns values");
    return 0;
}
