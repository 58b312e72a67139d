// Calibration file: schema keys, round trip, errors naming the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/imu_model.hpp>

namespace bbx::calib {
namespace {

Calibration example() {
  Calibration c;
  c.provenance.tool_version = "0.1.0";
  c.provenance.git_hash = "abc";
  c.provenance.created_utc = "2026-12-14T19:00:00Z";
  c.provenance.input_sha256 = std::string(64, 'a');
  c.gyro.calibrated = true;
  c.gyro.bias_rads = Eigen::Vector3d(0.0087, 0.0089, 0.0059);
  c.gyro.report.method = "mean";
  c.accel.calibrated = true;
  c.accel.offset_mps2 = Eigen::Vector3d(0.107, 0.188, 1.307);
  c.accel.matrix << 1.004, 0.003, -0.002, 0.0, 0.997, 0.004, 0.0, 0.0, 1.006;
  c.accel.report.method = "lsq";
  c.accel.report.model = "misalignment";
  c.accel.report.quality["norm_error_rms_after_mg"] = 0.5;
  c.accel.report.gates.push_back(gate_at_most("accel.residual", 0.5, 20.0, "mg", "x"));
  c.mag.calibrated = true;
  c.mag.hard_iron_uT = Eigen::Vector3d(14.6, 17.1, -38.4);
  c.mag.soft_iron << 1.04, 0.02, 0.0, 0.02, 0.92, 0.01, 0.0, 0.01, 1.05;
  c.mag.field_uT = 23.4;
  c.mag.report.method = "ellipsoid";
  c.mag.report.model = "sym";
  return c;
}

TEST(CalibrationFile, RequiredKeysHaveTheContractShapes) {
  const auto j = nlohmann::json::parse(write_calibration(example()));
  EXPECT_EQ(j.at("schema_version"), 1);
  EXPECT_EQ(j.at("gyro").at("bias_rads").size(), 3u);
  EXPECT_EQ(j.at("accel").at("offset_mps2").size(), 3u);
  EXPECT_EQ(j.at("accel").at("matrix").size(), 3u);
  EXPECT_EQ(j.at("accel").at("matrix").at(0).size(), 3u);
  EXPECT_DOUBLE_EQ(j.at("accel").at("matrix").at(0).at(1).get<double>(), 0.003);  // row-major
  EXPECT_EQ(j.at("mag").at("hard_iron_uT").size(), 3u);
  EXPECT_DOUBLE_EQ(j.at("mag").at("soft_iron").at(1).at(2).get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(j.at("mag").at("field_uT").get<double>(), 23.4);
  EXPECT_EQ(j.at("mag").at("frame"), "mag");
  EXPECT_EQ(j.at("provenance").at("input_sha256").get<std::string>().size(), 64u);
  EXPECT_EQ(j.at("accel").at("gates").at(0).at("name"), "accel.residual");
}

TEST(CalibrationFile, RoundTripIsExactAndDeterministic) {
  const std::string text = write_calibration(example());
  const Calibration back = read_calibration_text(text);
  EXPECT_EQ(back.accel.matrix, example().accel.matrix);
  EXPECT_EQ(back.mag.soft_iron, example().mag.soft_iron);
  EXPECT_EQ(back.gyro.bias_rads, example().gyro.bias_rads);
  EXPECT_EQ(back.mag.field_uT, example().mag.field_uT);
  EXPECT_EQ(write_calibration(back), text);
}

TEST(CalibrationFile, ErrorsNameTheField) {
  auto j = nlohmann::json::parse(write_calibration(example()));
  j["accel"]["matrix"][1] = {1.0, 2.0};
  try {
    (void)read_calibration_text(j.dump());
    FAIL();
  } catch (const CalibrationFileError& e) {
    EXPECT_EQ(e.field(), "/accel/matrix/1");
  }
  j = nlohmann::json::parse(write_calibration(example()));
  j["mag"].erase("hard_iron_uT");
  try {
    (void)read_calibration_text(j.dump());
    FAIL();
  } catch (const CalibrationFileError& e) {
    EXPECT_EQ(e.field(), "/mag/hard_iron_uT");
  }
  j = nlohmann::json::parse(write_calibration(example()));
  j["schema_version"] = 2;
  EXPECT_THROW((void)read_calibration_text(j.dump()), CalibrationFileError);
  EXPECT_THROW((void)read_calibration_text("{not json"), CalibrationFileError);
}

// Fuzz finding: a number that overflows a double is valid JSON grammar but nlohmann throws
// out_of_range (not parse_error) for it; it must still be a CalibrationFileError, never terminate.
TEST(CalibrationFile, NumberThatOverflowsADoubleIsAFileError) {
  std::string text = write_calibration(example());
  const auto at = text.find("0.0087");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 6, "1.5e604998758");
  EXPECT_THROW((void)read_calibration_text(text), CalibrationFileError);
}

TEST(ImuModelApply, CorrectionModelsOfTheContract) {
  const Calibration c = example();
  imu::ImuSample s;
  s.accel_mps2 = Eigen::Vector3d(1.0, 2.0, 9.0);
  s.gyro_rads = Eigen::Vector3d(0.1, 0.2, 0.3);
  s.mag_uT = Eigen::Vector3d(20.0, -5.0, 7.0);
  s.accel_raw.xyz = {1, 2, 3};
  s.index = 42;
  const imu::ImuSample o = ImuModel(c).apply(s);
  EXPECT_EQ(o.accel_mps2, c.accel.matrix * (s.accel_mps2 - c.accel.offset_mps2));
  EXPECT_EQ(o.gyro_rads, s.gyro_rads - c.gyro.bias_rads);
  EXPECT_EQ(o.mag_uT, c.mag.soft_iron * (s.mag_uT - c.mag.hard_iron_uT));
  EXPECT_EQ(o.accel_raw, s.accel_raw);
  EXPECT_EQ(o.index, 42u);
}

// Fuzz findings: an optional member of the wrong type (provenance "forced" an array, a gate a
// number) threw nlohmann's type_error past the reader; it is a CalibrationFileError naming it.
TEST(CalibrationFile, OptionalMembersOfTheWrongTypeNameTheField) {
  auto j = nlohmann::json::parse(write_calibration(example()));
  j["provenance"]["forced"] = {1.0, 2.0};
  try {
    (void)read_calibration_text(j.dump());
    FAIL();
  } catch (const CalibrationFileError& e) {
    EXPECT_EQ(e.field(), "/provenance/forced");
  }
  j = nlohmann::json::parse(write_calibration(example()));
  j["accel"]["gates"][0] = 3.0;
  try {
    (void)read_calibration_text(j.dump());
    FAIL();
  } catch (const CalibrationFileError& e) {
    EXPECT_EQ(e.field(), "/accel/gates/0");
  }
  j = nlohmann::json::parse(write_calibration(example()));
  j["accel"]["gates"][0]["unit"] = false;
  try {
    (void)read_calibration_text(j.dump());
    FAIL();
  } catch (const CalibrationFileError& e) {
    EXPECT_EQ(e.field(), "/accel/gates/0/unit");
  }
}

}  // namespace
}  // namespace bbx::calib
