#ifndef tfadDocumentedFigures_h
#define tfadDocumentedFigures_h

// What the figure tests share: a document of the checkout, and a figure formatted to the digits
// the document quotes it with. A test computes a figure on the data the document names and
// expects the document to state it, so changing a figure means changing its test.
#include "tfadCommandLineTestSupport.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace tfad::test
{
/** The text of a file of the checkout, e.g. "README.md" or "docs/Results.md". */
inline std::string
DocumentText(const std::string & relativePath)
{
  std::ifstream in(std::string(TFAD_SOURCE_DIR) + "/" + relativePath);
  EXPECT_TRUE(in.good()) << relativePath;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/** `value` with `digits` decimals, as the documents print figures: Fixed(3.117, 2) == "3.12". */
inline std::string
Fixed(double value, int digits)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

/** Expects `document` (a path of the checkout) to contain `statement`. */
inline void
ExpectStated(const std::string & document, const std::string & statement)
{
  EXPECT_NE(DocumentText(document).find(statement), std::string::npos)
    << document << " does not state \"" << statement << "\" (the figure measured now)";
}
/** A data set a figure is measured on: a series of the shared real CT or a phantom, and its TF. */
struct DataSet
{
  const char * name;
  const char * series;  ///< a folder of ../shared/data/dcm_qa_ct, or empty for the phantom
  const char * phantom; ///< `tfad phantom` arguments, for a phantom
  const char * tf;      ///< of ExampleData/TransferFunctions
};

inline std::ostream &
operator<<(std::ostream & out, const DataSet & d)
{
  return out << d.name;
}

/** `d` compressed by `tfad compress` into `folder`/volume.tfad (a phantom written by `tfad
 *  phantom` first); nothing when the shared real CT it names is absent. */
inline std::optional<std::filesystem::path>
CompressedDataSet(const DataSet & d, const std::filesystem::path & folder)
{
  std::filesystem::path source = std::filesystem::path(TFAD_SHARED_DATA_DIR) / "dcm_qa_ct" / d.series;
  if (*d.series == '\0')
  {
    source = folder / "series";
    const Result written = Tfad("phantom " + std::string(d.phantom) + " -o " + source.string());
    EXPECT_EQ(written.exitCode, 0) << written.err;
  }
  else if (!std::filesystem::exists(source))
  {
    return std::nullopt;
  }
  const std::filesystem::path sidecar = folder / "volume.tfad";
  const Result                compressed = Tfad("compress " + source.string() + " -o " + sidecar.string());
  EXPECT_EQ(compressed.exitCode, 0) << compressed.err;
  return sidecar;
}

/** A test name of a data set: its name's letters and digits up to the first space, "Phantom" added for a phantom. */
inline std::string
DataSetTestName(const DataSet & d)
{
  std::string name;
  for (const char * c = d.name; *c != '\0' && *c != ' '; ++c)
  {
    if (std::isalnum(static_cast<unsigned char>(*c)))
    {
      name += *c;
    }
  }
  return *d.series == '\0' ? name + "Phantom" : name;
}

/** The timing-free figures of one row of an experiment's results.csv. */
struct ExperimentRun
{
  double ratio = 0;
  double deltaE = 0;
  double maxDeltaE = 0;
};

/** The rows of an experiment's results.csv by label (the columns read come before the CSV's last,
 *  its free-text note, so a plain split by commas finds them). */
inline std::map<std::string, ExperimentRun>
ReadRuns(const std::filesystem::path & csv)
{
  std::ifstream in(csv);
  EXPECT_TRUE(in.good()) << csv;
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t> column;
  {
    std::istringstream header(line);
    std::size_t        n = 0;
    for (std::string name; std::getline(header, name, ','); ++n)
    {
      column[name] = n;
    }
  }
  std::map<std::string, ExperimentRun> runs;
  while (std::getline(in, line))
  {
    std::vector<std::string> fields;
    std::istringstream       row(line);
    for (std::string field; std::getline(row, field, ',');)
    {
      fields.push_back(field);
    }
    const auto number = [&](const char * name) { return std::stod(fields.at(column.at(name))); };
    runs[fields.at(column.at("label"))] = ExperimentRun{ number("achieved_ratio"), number("dE_rms"), number("max_dE") };
  }
  return runs;
}
} // namespace tfad::test

#endif
