#include "tfadTransferFunction.h"
#include "tfadThrownError.h"

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <fstream>

namespace
{
const char * kJson = R"({
  "name": "bone",
  "color":   [[100, 0.5, 0.2, 0.1], [1100, 1.0, 1.0, 0.9]],
  "opacity": [[200, 0.0], [300, 0.4], [2000, 0.8]]
})";

// The shape of a 3D Slicer presets.xml entry (values made up for the test).
const char * kSlicer = R"(<?xml version="1.0" encoding="UTF-8"?>
<VolumeProperties>
  <VolumeProperty name="CT-Test" interpolation="1" shade="1" ambient="0.1" diffuse="0.9"
    gradientOpacity="4 0 1 255 1" scalarOpacity="6 -1000 0 100 0.2 500 0.6"
    colorTransfer="8 -1000 0 0 0 500 1 0.5 0.25" />
  <VolumeProperty name="CT-Other" scalarOpacity="2 0 1" colorTransfer="4 0 1 1 1" />
</VolumeProperties>)";

using Code = tfad::TransferFunctionErrorCode;

/** Expects the preset X of `xml` to be refused with `code` and `message`. */
void
ExpectSlicerError(const std::string & xml, Code code, const std::string & message)
{
  tfad::test::ExpectError<tfad::TransferFunctionError>([&] { tfad::TransferFunction::FromSlicerPresets(xml, "X"); }, code,
                                                       message);
}

void
ExpectJsonError(const std::string & json, Code code, const std::string & message)
{
  tfad::test::ExpectError<tfad::TransferFunctionError>([&] { tfad::TransferFunction::FromJson(json); }, code, message);
}
} // namespace

TEST(TransferFunction, InterpolatesLinearlyAndHoldsTheEnds)
{
  const tfad::TransferFunction tf = tfad::TransferFunction::FromJson(kJson);
  EXPECT_EQ(tf.Name(), "bone");
  EXPECT_FLOAT_EQ(tf.Evaluate(-500).alpha, 0.0f);
  EXPECT_FLOAT_EQ(tf.Evaluate(250).alpha, 0.2f);
  EXPECT_FLOAT_EQ(tf.Evaluate(5000).alpha, 0.8f);
  EXPECT_FLOAT_EQ(tf.Evaluate(600).r, 0.75f);
  EXPECT_FLOAT_EQ(tf.Evaluate(0).g, 0.2f);
  EXPECT_NEAR(tf.MaxOpacity(-1000, 299), 0.396, 1e-12);
  EXPECT_DOUBLE_EQ(tf.MaxOpacity(250, 2500), 0.8);
  EXPECT_DOUBLE_EQ(tf.MaxOpacity(-1000, 200), 0.0);
  // JSON out and in again is the same function.
  const tfad::TransferFunction again = tfad::TransferFunction::FromJson(tf.ToJson());
  for (double v : { -100.0, 250.0, 777.0 })
  {
    EXPECT_EQ(again.Evaluate(v), tf.Evaluate(v));
  }
}

TEST(TransferFunction, BadJsonSaysWhat)
{
  const auto syntax = tfad::test::ThrownError<tfad::TransferFunctionError>([] { tfad::TransferFunction::FromJson("{"); });
  ASSERT_TRUE(syntax);
  EXPECT_EQ(syntax->first, Code::Syntax);
  EXPECT_EQ(syntax->second.rfind("transfer function JSON: ", 0), 0u) << syntax->second;
  ExpectJsonError(R"({"color": [[0, 2, 0, 0]], "opacity": [[0, 0]]})", Code::OutOfRange,
                  "transfer function: colour components must lie in [0, 1] (at value 0.000000)");
  ExpectJsonError(R"({"color": [[0, 1, 0]], "opacity": [[0, 0]]})", Code::Shape,
                  "transfer function: each colour point is [value, r, g, b]");
  ExpectJsonError(R"({"color": [[0, 1, 0, 0]], "opacity": [[0, 0, 1]]})", Code::Shape,
                  "transfer function: each opacity point is [value, opacity per mm]");
  ExpectJsonError(R"({"color": [], "opacity": [[0, 0]]})", Code::OutOfRange,
                  "transfer function: a transfer function needs at least one colour and one opacity point");
  ExpectJsonError(R"({"color": [[0, 1, 0, 0]], "opacity": [[0, 0]], "shading": {"shade": true, "diffuse": 2}})",
                  Code::OutOfRange, "transfer function: shading: diffuse must lie in [0, 1], not 2.000000");
  const auto shape = tfad::test::ThrownError<tfad::TransferFunctionError>(
    [] { tfad::TransferFunction::FromJson(R"({"color": [[0, 1, 0, 0]]})"); });
  ASSERT_TRUE(shape);
  EXPECT_EQ(shape->first, Code::Shape) << shape->second;
  const auto unreadable = tfad::test::ThrownError<tfad::TransferFunctionError>(
    [] { tfad::TransferFunction::Load("/nonexistent/tf.json"); });
  ASSERT_TRUE(unreadable);
  EXPECT_EQ(unreadable->first, Code::Io);
  EXPECT_EQ(unreadable->second, "/nonexistent/tf.json: cannot open the transfer function");
  // A device or a huge file is not read to its end.
  const auto endless = tfad::test::ThrownError<tfad::TransferFunctionError>([] { tfad::TransferFunction::Load("/dev/zero"); });
  ASSERT_TRUE(endless);
  EXPECT_EQ(endless->first, Code::Io);
  EXPECT_EQ(endless->second, "/dev/zero: more than 16 MiB; not a transfer function or preset file");
}

TEST(TransferFunction, ImportsSlicerPresets)
{
  const tfad::TransferFunction tf = tfad::TransferFunction::FromSlicerPresets(kSlicer, "CT-Test");
  EXPECT_EQ(tf.Opacity().size(), 3u);
  EXPECT_EQ(tf.Color().size(), 2u);
  EXPECT_FLOAT_EQ(tf.Evaluate(100).alpha, 0.2f);
  // Slicer's colours are display (sRGB) values, kept as they are and flagged so.
  EXPECT_TRUE(tf.DisplayColors());
  EXPECT_FLOAT_EQ(tf.Evaluate(500).b, 0.25f);
  EXPECT_FLOAT_EQ(tf.Evaluate(500).r, 1.0f);
  const tfad::TransferFunction again = tfad::TransferFunction::FromJson(tf.ToJson());
  EXPECT_TRUE(again.DisplayColors());
  EXPECT_FALSE(tfad::TransferFunction::FromJson(kJson).DisplayColors());
  ExpectJsonError(R"({"color": [[0, 1, 0, 0]], "opacity": [[0, 0]], "colorSpace": "srgb"})", Code::UnknownName,
                  "transfer function: colorSpace is \"linear\" or \"display\", not \"srgb\"");
  tfad::test::ExpectError<tfad::TransferFunctionError>(
    [] { tfad::TransferFunction::FromSlicerPresets(kSlicer, "CT-Missing"); }, Code::UnknownName,
    "no Slicer preset named CT-Missing");
  ExpectSlicerError(R"(<VolumeProperty name="X" scalarOpacity="4 0 1" colorTransfer="4 0 1 1 1" />)", Code::Shape,
                    "Slicer preset X: scalarOpacity announces 4 numbers but has 2");
  ExpectSlicerError(R"(<VolumeProperty name="X" scalarOpacity="3 0 1 2" colorTransfer="4 0 1 1 1" />)", Code::Shape,
                    "Slicer preset X: lists of the wrong shape");
  ExpectSlicerError(R"(<VolumeProperty name="X" colorTransfer="4 0 1 1 1" />)", Code::Shape,
                    "Slicer preset X has no scalarOpacity");
  ExpectSlicerError(R"(<VolumeProperty name="X" scalarOpacity="-2 0 1" colorTransfer="4 0 1 1 1" />)", Code::Shape,
                    "Slicer preset X: scalarOpacity does not start with a count of numbers");
  ExpectSlicerError(R"(<VolumeProperty name="X" scalarOpacity="2 0 one" colorTransfer="4 0 1 1 1" />)", Code::Shape,
                    "Slicer preset X: scalarOpacity announces 2 numbers but has 1 and text that is not a number");

  const auto path = std::filesystem::path(TFAD_TEST_OUTPUT_DIR) / "presets.xml";
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << kSlicer;
  EXPECT_FLOAT_EQ(tfad::TransferFunction::Load(path.string() + ":CT-Other").Evaluate(3).alpha, 1.0f);
}

TEST(TransferFunction, SlicerPresetsBringTheirShadingAndMipTheirCompositing)
{
  // CT-Test gives shade, ambient and diffuse; specular and its power are TFAD's defaults.
  const tfad::TransferFunction shaded = tfad::TransferFunction::FromSlicerPresets(kSlicer, "CT-Test");
  ASSERT_TRUE(shaded.Shading());
  EXPECT_TRUE(shaded.Shading()->shade);
  EXPECT_EQ(shaded.Shading()->lighting, (tfad::Lighting{ 0.1, 0.9, 0.2, 40 }));
  EXPECT_EQ(shaded.IntendedCompositing(), tfad::Compositing::Emission);
  // No shade attribute: the TF says nothing of shading; the scene decides.
  EXPECT_FALSE(tfad::TransferFunction::FromSlicerPresets(kSlicer, "CT-Other").Shading());

  const std::string mip = R"(<VolumeProperty name="CT-MIP" shade="0" specular="0.5" specularPower="1" )"
                          R"(scalarOpacity="4 -600 0 700 1" colorTransfer="4 0 1 1 1" />)";
  const tfad::TransferFunction projection = tfad::TransferFunction::FromSlicerPresets(mip, "CT-MIP");
  EXPECT_EQ(projection.IntendedCompositing(), tfad::Compositing::Maximum);
  EXPECT_EQ(tfad::ParseCompositing("mip"), tfad::Compositing::Maximum);
  tfad::test::ExpectError<tfad::TransferFunctionError>([] { tfad::ParseCompositing("max"); }, Code::UnknownName,
                                                       "unknown compositing 'max' (composite, mip or minip)");
  EXPECT_FALSE(projection.Shading()->shade);
  EXPECT_EQ(projection.Shading()->lighting, (tfad::Lighting{ 0.3, 0.7, 0.5, 1 }));

  // The JSON format carries the same (docs/TransferFunctionFormat.md).
  const tfad::TransferFunction again = tfad::TransferFunction::FromJson(shaded.ToJson());
  EXPECT_EQ(again.Shading(), shaded.Shading());
  EXPECT_FALSE(tfad::TransferFunction::FromJson(kJson).Shading());

  ExpectSlicerError(R"(<VolumeProperty name="X" shade="1" ambient="1.5" scalarOpacity="2 0 1" colorTransfer="4 0 1 1 1" />)",
                    Code::OutOfRange, "Slicer preset X: ambient must lie in [0, 1], not 1.500000");
  ExpectSlicerError(R"(<VolumeProperty name="X" shade="yes" scalarOpacity="2 0 1" colorTransfer="4 0 1 1 1" />)", Code::Shape,
                    "Slicer preset X: shade is not a number");
  ExpectSlicerError(R"(<VolumeProperty name="X" shade="1" specularPower="300" scalarOpacity="2 0 1" colorTransfer="4 0 1 1 1" />)",
                    Code::OutOfRange, "Slicer preset X: specularPower must lie in [0, 128], not 300.000000");
}

TEST(TransferFunction, ExtremesAreRefusedNotRenderedBlank)
{
  // Points at +-1e308: their differences overflow, the TF would be NaN everywhere.
  ExpectJsonError(R"({"color": [[0, 1, 1, 1]], "opacity": [[-1e308, 0], [1e308, 1]]})", Code::OutOfRange,
                  "transfer function: a point at value -1e+308; points lie within 1e+07 of 0 (CT's values lie within 4000)");
  std::vector<tfad::TransferFunction::OpacityPoint> many(100001, { 0, 0 });
  for (std::size_t k = 0; k < many.size(); ++k)
  {
    many[k].value = double(k);
  }
  tfad::test::ExpectError<tfad::TransferFunctionError>([&] { tfad::TransferFunction("many", { { 0, 1, 1, 1 } }, many); },
                                                       Code::OutOfRange, "100002 points; a transfer function has at most 100000");
  // Teeth between whole HU: opacity at every half value, none at the whole ones the volume holds.
  std::vector<tfad::TransferFunction::OpacityPoint> teeth;
  for (int v = -100; v < 100; ++v)
  {
    teeth.push_back({ v - 0.25, 0 });
    teeth.push_back({ v + 0.5, 0.8 });
    teeth.push_back({ v + 0.75, 0 });
    teeth.push_back({ v + 1.0, 0 });
  }
  const tfad::TransferFunction comb("comb", { { 0, 1, 1, 1 } }, teeth);
  const tfad::StoredValueEncoding hu = tfad::StoredValueEncoding::PlainInt16();
  tfad::test::ExpectError<tfad::TransferFunctionError>(
    [&] { tfad::TransferFunctionTable(comb, hu, -50, 50); }, Code::OutOfRange,
    "transfer function comb: its opacity lies only between the values the volume holds (steps of 1 from -50 to 50), so "
    "nothing would show; give its points at least that far apart");
  // The same TF over values it has no opacity at all for is just transparent.
  EXPECT_NO_THROW(tfad::TransferFunctionTable(comb, hu, 200, 300));
}

TEST(TransferFunctionTable, EveryStoredValueHasItsEntryWithStepCorrectedOpacity)
{
  const tfad::TransferFunction tf = tfad::TransferFunction::FromJson(kJson);
  const tfad::StoredValueEncoding ct; // unsigned 12 bit, intercept -1024
  const tfad::TransferFunctionTable table(tf, ct, 0, 4095);
  EXPECT_EQ(table.Entries().size(), 4096u);
  const auto & at250 = table[250 + 1024];
  EXPECT_NEAR(tfad::TransferFunctionTable::SegmentOpacity(at250.tau, 1.0), 0.2, 1e-6);
  // Two half-millimetre steps make one millimetre: 1 - (1 - a)^2 = a for a's half-step opacity.
  const double half = tfad::TransferFunctionTable::SegmentOpacity(at250.tau, 0.5);
  EXPECT_NEAR(1 - (1 - half) * (1 - half), 0.2, 1e-6);
  EXPECT_FLOAT_EQ(table[0].tau, 0.0f);
  EXPECT_FLOAT_EQ(table[1100 + 1024].r, 1.0f);
}
