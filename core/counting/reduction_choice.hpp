// How reduction `auto` becomes one strategy: from this machine's calibration (`synvis calibrate`)
// where one was measured for this GL renderer and back end, else from a default table measured on
// Mesa llvmpipe (reduction_choice.cpp says where its figures come from).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <synvis/reduction.hpp>
#include <synvis/status.hpp>

#include "core/query/pixel_compare.hpp"
#include "core/rhi/caps.hpp"
#include "core/rhi/device_declaration.hpp"

namespace synvis {

// A calibration holds for one driver and back end: the GL renderer and version strings, verbatim,
// the back end's name, and the capability mask (a masked context counts differently).
struct CalibrationKey {
    std::string renderer, version, backend, disabled;
    bool operator==(const CalibrationKey& o) const {
        return renderer == o.renderer && version == o.version && backend == o.backend && disabled == o.disabled;
    }
};

// The fastest strategy measured for one algorithm at one size.
struct CalibrationEntry {
    std::string algorithm;  // algorithmName()
    int width = 0, height = 0;
    std::string reduction;  // Reduction::name()
    double count_ms = 0;    // its median compare + reduce time
    std::vector<std::pair<std::string, double>> candidates;  // every strategy measured, median count ms
};

struct Calibration {
    CalibrationKey key;
    std::string context;   // the context provider it was measured on, for the reader
    std::string measured;  // UTC time, for the reader
    std::vector<CalibrationEntry> entries;
};

struct CalibrationFile {
    std::vector<Calibration> calibrations;
};

// $SYNVIS_CALIBRATION, else $XDG_CACHE_HOME/synvis/calibration.json, else ~/.cache/synvis/calibration.json.
std::string calibrationPath();

// `caps` are the context's, after the capability mask (its `disabled` list is part of the key).
CalibrationKey calibrationKey(const Caps& caps, const std::string& backend);

// A missing file is an empty calibration; anything else unreadable is a BadInput error naming the
// file and what is wrong with it.
Result<CalibrationFile> readCalibrationFile(const std::string& path);
std::string calibrationToJson(const CalibrationFile& file);
Status writeCalibrationFile(const std::string& path, const CalibrationFile& file);  // creates folders
// Puts `calibration` in the file, replacing one with the same key.
void replaceCalibration(CalibrationFile& file, Calibration calibration);

struct ReductionChoice {
    Reduction reduction;
    std::string reason;  // "calibrated: ..." or "default table: ..."
};

// The calibrated entry nearest in pixel count for this key and algorithm, where one runs on the
// device (resolveReduction in core/counting/reduction_support.hpp says); else the default table's row.
ReductionChoice chooseReduction(const CalibrationFile& file, const Caps& caps, const rhi::DeviceDeclaration& device,
                                const std::string& backend, Algorithm algorithm, int width, int height);
// The default table's row for a device of this kind (its declaration, not its name) at this size.
ReductionChoice defaultTableChoice(const Caps& caps, const rhi::DeviceDeclaration& device, Algorithm algorithm,
                                   int width, int height);

}  // namespace synvis
