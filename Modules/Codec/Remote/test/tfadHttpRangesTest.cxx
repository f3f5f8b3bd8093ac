#include "tfadHttpRanges.h"

#include <gtest/gtest.h>

TEST(HttpRanges, ContentRangeIsParsedStrictly)
{
  const auto range = tfad::ParseContentRange("bytes 100-199/1000");
  ASSERT_TRUE(range);
  EXPECT_TRUE(range->served);
  EXPECT_EQ(range->first, 100u);
  EXPECT_EQ(range->last, 199u);
  EXPECT_EQ(range->total, 1000u);
  const auto unsatisfied = tfad::ParseContentRange(" bytes */47");
  ASSERT_TRUE(unsatisfied);
  EXPECT_FALSE(unsatisfied->served);
  EXPECT_EQ(unsatisfied->total, 47u);
  const auto unknownTotal = tfad::ParseContentRange("bytes 0-9/*");
  ASSERT_TRUE(unknownTotal);
  EXPECT_FALSE(unknownTotal->total);
  for (const char * bad : { "", "bytes", "bytes 9-0/100", "bytes 0-100/100", "items 0-1/2", "bytes 0-1", "bytes */*",
                            "bytes 0-99999999999999999999999/1" })
  {
    EXPECT_FALSE(tfad::ParseContentRange(bad)) << bad;
  }
  EXPECT_EQ(tfad::RangeList({ { 0, 10 }, { 100, 1 } }), "0-9,100-100");
}

TEST(HttpRanges, MultipartBodiesGiveTheirParts)
{
  EXPECT_EQ(tfad::MultipartBoundary("multipart/byteranges; boundary=00000000000000000002"), "00000000000000000002");
  EXPECT_EQ(tfad::MultipartBoundary("Multipart/ByteRanges; boundary=\"a b\"; x=y"), "a b");
  EXPECT_EQ(tfad::MultipartBoundary("application/octet-stream"), "");
  const std::string text = "\r\n--B\r\nContent-Type: application/octet-stream\r\nContent-Range: bytes 2-4/10\r\n\r\n"
                           "abc\r\n--B\r\ncontent-range: bytes 7-8/10\r\n\r\nxy\r\n--B--\r\n";
  const std::vector<std::uint8_t> body(text.begin(), text.end());
  const auto                      parts = tfad::ParseMultipartByteRanges("B", body);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].offset, 2u);
  EXPECT_EQ(std::string(reinterpret_cast<const char *>(parts[0].data), parts[0].length), "abc");
  EXPECT_EQ(parts[1].offset, 7u);
  EXPECT_EQ(std::string(reinterpret_cast<const char *>(parts[1].data), parts[1].length), "xy");
  const auto fails = [](const std::string & t) {
    try
    {
      tfad::ParseMultipartByteRanges("B", std::vector<std::uint8_t>(t.begin(), t.end()));
      return std::string();
    }
    catch (const std::runtime_error & e)
    {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(fails(text.substr(0, 80)), "a multipart/byteranges part shorter than its Content-Range (truncated)");
  EXPECT_EQ(fails(text.substr(0, text.size() - 8)), "a multipart/byteranges response without its closing boundary");
  EXPECT_EQ(fails("\r\n--B\r\nContent-Type: x\r\n\r\nabc\r\n--B--"),
            "a multipart/byteranges part without a valid Content-Range");
}
