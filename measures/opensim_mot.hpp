// OpenSim motion files (.mot, .sto): a table of coordinates over time, such
// as the clinical joint angles of ../shared/mocap/gait/opensim-gait2354
// (docs/reproducibility_selectivity.md, "The OpenSim gait file").
//
// What the reader accepts (OpenSim's Storage text format, versions 1 and 0):
//
//   name                       the first line (e.g. "Coordinates")
//   key=value | key value      header lines, any number: nRows / datarows,
//                              nColumns / datacolumns (whole numbers, checked
//                              against the table when given), inDegrees
//                              (yes | no); other lines are free text
//   endheader
//   time <TAB> label ...       column labels, tabs or spaces between
//   t v v ...                  one row per sample, nColumns numbers each
//
// LF or CRLF line endings; blank lines after the header are ignored. The
// first label must be `time`; times increase and are uniformly sampled
// (every time within half a step of first + k · step, step = the mean) —
// the rate of the motion is 1 / step. Columns whose label ends in `_tx`,
// `_ty` or `_tz` are translations (metres); every other one is a rotation,
// converted to degrees when inDegrees=no.
//
// Every problem is a diagnostic at its file:line:col (codes E401-E408, see
// docs/reproducibility_selectivity.md; row problems up to 20); the reader
// returns nullopt when there is any.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "diagnostics/diagnostic.hpp"
#include "diagnostics/source_file.hpp"
#include "runtime/clip.hpp"

namespace hal::measures {

struct MotColumn {
    std::string label;
    bool translation = false;    // label ends in _tx, _ty or _tz
    std::vector<double> values;  // one per row: degrees (rotations) or as written (translations)
};

struct MotTable {
    std::string name;               // the first line
    std::vector<double> times;      // seconds, one per row
    std::vector<MotColumn> columns; // the columns after `time`, in file order
    double frame_time = 0;          // the mean step of `times`

    // Index of the column labelled `label`; -1 when absent.
    int find(std::string_view label) const;
};

std::optional<MotTable> read_mot(const SourceFile& file, Diagnostics& diagnostics);

// The table as a motion the analyzer reads: a root joint `ground` without
// channels and one joint per column, named by its label, with a single
// channel (Xrotation for a rotation, Xposition for a translation) and a zero
// offset; frame_time from the table. So `analyze` and `select_dofs` work on
// it as on any capture ("hip_flexion_r" selects that column).
runtime::Motion mot_motion(const MotTable& table);

}  // namespace hal::measures
