// The report as a reader sees it: rendered by headless Chromium, every image and plot drawn.
#include "tfadPrerequisite.h"
#include "tfadExperimentReport.h"
#include "tfadExperimentTestData.h"
#include "tfadTestFolder.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace
{
/** The first browser on the path, or empty. */
std::string
FindChromium()
{
  for (const char * name : { "chromium", "chromium-browser" })
  {
    if (std::system(("command -v " + std::string(name) + " >/dev/null 2>&1").c_str()) == 0)
    {
      return name;
    }
  }
  return "";
}

/** Runs headless Chromium on a page; returns its stdout. As root, the sandbox cannot start. */
std::string
RunChromium(const std::string & browser, const std::string & arguments, const fs::path & page)
{
  const std::string command = browser + " --headless --no-sandbox --disable-gpu --hide-scrollbars "
                                        "--force-device-scale-factor=1 --virtual-time-budget=10000 " +
                              arguments + " file://" + fs::absolute(page).string() + " 2>/dev/null";
  std::string output;
  FILE *      pipe = ::popen(command.c_str(), "r");
  char        buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
  {
    output.append(buffer, n);
  }
  ::pclose(pipe);
  return output;
}

/** Where the page put an image or a plot, and whether an image loaded. */
struct Box
{
  std::string tag, name;
  int         x = 0, y = 0, width = 0, height = 0;
  bool        loaded = false;
};

/** Measures every <img> and <svg> after the page loaded, into a <pre> appended last (moving nothing). */
constexpr const char * kMeasuringScript = R"(<script>
addEventListener('load', () => {
  const lines = [document.documentElement.scrollWidth + ' ' + document.documentElement.scrollHeight];
  for (const e of document.querySelectorAll('img, svg')) {
    const r = e.getBoundingClientRect();
    const name = e.tagName === 'IMG' ? e.getAttribute('src') : (e.querySelector('text') || {}).textContent || 'svg';
    const loaded = e.tagName !== 'IMG' || (e.complete && e.naturalWidth > 0);
    lines.push([e.tagName.toLowerCase(), Math.round(r.left + scrollX), Math.round(r.top + scrollY),
                Math.round(r.width), Math.round(r.height), loaded ? 1 : 0, name].join(' '));
  }
  const pre = document.createElement('pre');
  pre.id = 'measured';
  pre.textContent = lines.join('\n');
  document.body.appendChild(pre);
});
</script>)";

/** The layout a reader meets: the document's width against the window's, label boxes that meet
 *  another in the same plot (as the browser sets the text), and where the answer and the first figure are. */
constexpr const char * kLayoutScript = R"(<script>
addEventListener('load', () => {
  let labels = 0, overlaps = 0;
  for (const svg of document.querySelectorAll('svg.plot')) {
    const boxes = [...svg.querySelectorAll('text.label')].map(t => t.getBBox());
    labels += boxes.length;
    for (let a = 0; a < boxes.length; ++a)
      for (let b = a + 1; b < boxes.length; ++b) {
        const p = boxes[a], q = boxes[b];
        if (p.x < q.x + q.width && q.x < p.x + p.width && p.y < q.y + q.height && q.y < p.y + p.height) ++overlaps;
      }
  }
  const answer = document.querySelector('.answer').getBoundingClientRect();
  const figure = document.querySelector('svg.plot').getBoundingClientRect();
  const pre = document.createElement('pre');
  pre.id = 'layout';
  pre.textContent = [document.documentElement.scrollWidth, innerWidth, labels, overlaps, Math.round(answer.bottom),
                     Math.round(figure.top), Math.round(figure.width)].join(' ');
  document.body.appendChild(pre);
});
</script>)";

struct Rgb
{
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
  const unsigned char * At(int x, int y) const { return pixels.data() + 3 * (std::size_t(y) * std::size_t(width) + std::size_t(x)); }
};

Rgb
ReadPngRgb(const fs::path & path)
{
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Rgb rgb;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
  {
    return rgb;
  }
  image.format = PNG_FORMAT_RGB;
  rgb.pixels.resize(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, rgb.pixels.data(), 0, nullptr))
  {
    rgb.width = int(image.width);
    rgb.height = int(image.height);
  }
  return rgb;
}
} // namespace

TEST(ReportInBrowser, EveryImageAndPlotIsDrawn)
{
  const std::string browser = FindChromium();
  if (browser.empty())
  {
    TFAD_PREREQUISITE_MISSING("no chromium on the path (scripts/setup.sh installs Debian's)");
  }
  const fs::path           folder = tfad::test::FreshTestFolder();
  tfad::ExperimentSettings settings = tfad::test::QuickSettings();
  settings.schemes = { "hq", "fast", "rece", "uni", "wq", "hq-levels" };
  settings.render.width = settings.render.height = 96;
  settings.sweepSteps = { 1, 2 };
  const fs::path               report = folder / "report";
  const tfad::ExperimentResult result = tfad::RunExperiment(tfad::test::SmallAbdomen(folder), settings, report.string());
  tfad::WriteReportHtml(result, (report / "index.html").string());

  // A copy that measures itself, beside the page so that its images resolve alike.
  std::ifstream     in(report / "index.html");
  std::stringstream text;
  text << in.rdbuf();
  std::string html = text.str();
  html.insert(html.find("</body>"), kMeasuringScript);
  std::ofstream(report / "measured.html") << html;

  // Nothing wider than the window, at a desktop's width and a narrow one; no label on another;
  // the answer and the figure of time against ΔE in the first screen.
  html = text.str();
  html.insert(html.find("</body>"), kLayoutScript);
  std::ofstream(report / "layout.html") << html;
  for (const int window : { 1400, 800 })
  {
    SCOPED_TRACE(window);
    const std::string layout =
      RunChromium(browser, "--window-size=" + std::to_string(window) + ",1000 --dump-dom", report / "layout.html");
    const std::size_t at = layout.find("<pre id=\"layout\">");
    ASSERT_NE(at, std::string::npos) << layout.substr(0, 400);
    std::istringstream figures(layout.substr(at + 17));
    int scrollWidth = 0, innerWidth = 0, labels = 0, overlaps = -1, answerBottom = 0, figureTop = 0, figureWidth = 0;
    figures >> scrollWidth >> innerWidth >> labels >> overlaps >> answerBottom >> figureTop >> figureWidth;
    EXPECT_EQ(innerWidth, window);
    EXPECT_EQ(scrollWidth, window);
    EXPECT_GT(labels, 10);
    EXPECT_EQ(overlaps, 0);
    EXPECT_LT(answerBottom, 1000);
    EXPECT_LT(figureTop, 1000);
    EXPECT_GE(figureWidth, 600);
  }

  constexpr int     width = 1400;
  const std::string dom = RunChromium(browser, "--window-size=" + std::to_string(width) + ",1000 --dump-dom", report / "measured.html");
  const std::size_t begin = dom.find("<pre id=\"measured\">");
  ASSERT_NE(begin, std::string::npos) << "the page did not load in " << browser << ":\n" << dom.substr(0, 400);
  std::istringstream measured(dom.substr(begin + 19, dom.find("</pre>", begin) - begin - 19));
  int                pageWidth = 0, pageHeight = 0;
  measured >> pageWidth >> pageHeight;
  std::vector<Box> boxes;
  for (Box box; measured >> box.tag >> box.x >> box.y >> box.width >> box.height >> box.loaded;)
  {
    std::getline(measured, box.name);
    boxes.push_back(box);
  }
  std::size_t images = 0, plots = 0;
  for (const Box & box : boxes)
  {
    (box.tag == "img" ? images : plots) += 1;
  }
  // The full render, its crop, and a crop with its ΔE map for VL, Uni, HQ and Fast (with and
  // without occlusion) at the panel ratio; plots: 8 line plots, the LOD bars, the colour bar.
  EXPECT_GE(images, 2u + 2 * 6);
  EXPECT_GE(plots, 10u);

  ASSERT_LE(pageHeight, 16000) << "the page is too tall for one screenshot";
  const fs::path shot = folder / "report.png";
  RunChromium(browser, "--window-size=" + std::to_string(width) + "," + std::to_string(pageHeight) +
                         " --screenshot=" + shot.string(),
              report / "index.html");
  const Rgb page = ReadPngRgb(shot);
  ASSERT_EQ(page.width, width) << shot;
  ASSERT_EQ(page.height, pageHeight) << shot;
  for (const Box & box : boxes)
  {
    SCOPED_TRACE(box.tag + box.name);
    EXPECT_TRUE(box.loaded);
    ASSERT_GT(box.width, 20);
    ASSERT_GT(box.height, 10);
    ASSERT_LE(box.x + box.width, page.width);
    ASSERT_LE(box.y + box.height, page.height);
    std::size_t notWhite = 0, coloured = 0;
    for (int y = box.y; y < box.y + box.height; ++y)
      for (int x = box.x; x < box.x + box.width; ++x)
      {
        const unsigned char * p = page.At(x, y);
        const int             low = std::min({ p[0], p[1], p[2] }), high = std::max({ p[0], p[1], p[2] });
        notWhite += low < 240 ? 1 : 0;
        coloured += high - low > 60 ? 1 : 0;
      }
    const double area = double(box.width) * double(box.height);
    if (box.tag == "img")
    {
      // A render or a ΔE map on black: nearly all of it differs from the page.
      EXPECT_GT(double(notWhite) / area, 0.9);
    }
    else
    {
      // Axes and text, and data drawn in colour (every plot has a series other than the black one).
      EXPECT_GT(double(notWhite) / area, 0.01);
      EXPECT_GT(coloured, 40u);
    }
  }
}
