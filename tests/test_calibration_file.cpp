// The calibration file (`synvis calibrate` writes it, `--reduction auto` reads it) is read with the same
// JSON-path reader as scene files: every problem names the file, the JSON path and what was expected.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "core/counting/reduction_choice.hpp"

namespace fs = std::filesystem;
using namespace synvis;

namespace {

struct CalibrationScratch {
    fs::path file;
    CalibrationScratch() {
        std::random_device random;
        file = fs::temp_directory_path() / ("synvis-calibration-" + std::to_string(random()) + ".json");
    }
    ~CalibrationScratch() {
        std::error_code ec;
        fs::remove(file, ec);
    }
    Result<CalibrationFile> read(const std::string& text) const {
        std::ofstream(file, std::ios::binary) << text;
        return readCalibrationFile(file.string());
    }
};

const char* kEntry = R"({"algorithm": "false-color", "width": 512, "height": 512, "reduction": "cpu", "count_ms": 0.1})";

std::string calibrationWith(const std::string& entry) {
    return R"({"synvis_calibration": 1, "calibrations": [{"renderer": "r", "version": "v", "backend": "fbo-mrt",
               "disabled": "", "entries": [)" +
           entry + "]}]}";
}

}  // namespace

TEST_SUITE_BEGIN("core");

TEST_CASE("a calibration file reads back what it says, and each problem names its JSON path") {
    CalibrationScratch scratch;
    const Result<CalibrationFile> good = scratch.read(calibrationWith(kEntry));
    REQUIRE_MESSAGE(good.ok(), good.error().message);
    REQUIRE(good->calibrations.size() == 1);
    REQUIRE(good->calibrations[0].entries.size() == 1);
    CHECK(good->calibrations[0].key.backend == "fbo-mrt");
    CHECK(good->calibrations[0].entries[0].width == 512);
    CHECK(good->calibrations[0].entries[0].reduction == "cpu");

    struct Case {
        std::string text, path, expected;
    };
    const Case cases[] = {
        {calibrationWith(R"({"algorithm": "false-color", "height": 512, "reduction": "cpu", "count_ms": 0.1})"),
         "calibrations[0].entries[0].width", "missing"},
        {calibrationWith(R"({"algorithm": "false-color", "width": -4, "height": 512, "reduction": "cpu", "count_ms": 0.1})"),
         "calibrations[0].entries[0].width", "-4"},
        {calibrationWith(R"({"algorithm": "sonar", "width": 4, "height": 512, "reduction": "cpu", "count_ms": 0.1})"),
         "calibrations[0].entries[0].algorithm", "\"sonar\""},
        {calibrationWith(R"({"algorithm": "hazy", "width": 4, "height": 4, "reduction": "auto", "count_ms": 0.1})"),
         "calibrations[0].entries[0].reduction", "not auto"},
        {calibrationWith(R"({"algorithm": "hazy", "width": 4, "height": 4, "reduction": "cpu", "count_ms": "fast"})"),
         "calibrations[0].entries[0].count_ms", "\"fast\""},
        {R"({"synvis_calibration": 2, "calibrations": []})", "synvis_calibration", "got 2"},
        {R"({"synvis_calibration": 1, "calibrations": [{"renderer": 3}]})", "calibrations[0].renderer", "got 3"},
    };
    for (const Case& c : cases) {
        const Result<CalibrationFile> read = scratch.read(c.text);
        INFO(c.text);
        REQUIRE_FALSE(read.ok());
        CHECK(read.error().kind == ErrorKind::BadInput);
        const std::string& message = read.error().message;
        INFO(message);
        CHECK(message.rfind("calibration file " + scratch.file.string() + ": " + c.path + ": expected ", 0) == 0);
        CHECK(message.find(c.expected) != std::string::npos);
        CHECK(message.find("synvis calibrate") != std::string::npos);
    }
}

TEST_SUITE_END();
