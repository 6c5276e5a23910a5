// Record formatting round-trips exactly and the reader rejects what is not a records file.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "lgmd/io/record_format.hpp"

namespace lgmd::io {
namespace {

std::string line(const Record& r, RecordFormat f) {
  char buf[256];
  return {buf, format_record(r, f, buf, sizeof buf)};
}

TEST(RecordFormat, CsvLineByHand) {
  Record r;
  r.frame = 31;
  r.K = 123456.5;
  r.kappa = 0.375;
  r.ffi = 2.25;
  r.spike = true;
  r.collision = true;
  r.command = Command::avoid;
  EXPECT_EQ(line(r, RecordFormat::csv), "31,123456.5,0.375,2.25,1,1,0,avoid\n");
  EXPECT_EQ(line(r, RecordFormat::jsonl),
            "{\"frame\":31,\"K\":123456.5,\"kappa\":0.375,\"ffi\":2.25,\"spike\":1,\"collision\":1,\"ffi_alarm\":0,"
            "\"command\":\"avoid\"}\n");
  EXPECT_EQ(line(Record{}, RecordFormat::csv), "0,0,0,0,0,0,0,cruise\n");
}

TEST(RecordFormat, TooSmallBufferGivesZero) {
  char buf[8];
  EXPECT_EQ(format_record(Record{}, RecordFormat::jsonl, buf, sizeof buf), 0U);
}

TEST(RecordFormat, RandomRecordsRoundTripExactly) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> real(0, 1);
  for (RecordFormat f : {RecordFormat::csv, RecordFormat::jsonl}) {
    std::string text = f == RecordFormat::csv ? std::string(kCsvHeader) + "\n" : "";
    std::vector<Record> written;
    for (std::uint32_t k = 0; k < 500; ++k) {
      Record r;
      r.frame = k;
      r.K = std::ldexp(real(rng), static_cast<int>(rng() % 60));
      r.kappa = real(rng);
      r.ffi = real(rng) * 255;
      r.spike = (rng() & 1U) != 0;
      r.collision = (rng() & 1U) != 0;
      r.ffi_alarm = (rng() & 1U) != 0;
      r.command = static_cast<Command>(rng() % 3);
      written.push_back(r);
      text += line(r, f);
    }
    EXPECT_EQ(parse_records(text, "mem"), written);
  }
}

TEST(RecordFormat, ReaderRejectsBadFiles) {
  EXPECT_THROW(parse_records("", "x.csv"), RecordsError);
  EXPECT_THROW(parse_records("a,b,c\n1,2,3\n", "x.csv"), RecordsError);
  const std::string header = std::string(kCsvHeader) + "\n";
  EXPECT_THROW(parse_records(header + "0,0,0,0,0,0,0\n", "x.csv"), RecordsError);
  EXPECT_THROW(parse_records(header + "0,0,0,0,2,0,0,cruise\n", "x.csv"), RecordsError);
  EXPECT_THROW(parse_records(header + "0,0,0,0,0,0,0,fly\n", "x.csv"), RecordsError);
  EXPECT_THROW(parse_records(header + "-1,0,0,0,0,0,0,cruise\n", "x.csv"), RecordsError);
  EXPECT_THROW(parse_records(header + "0,nan?,0,0,0,0,0,cruise\n", "x.csv"), RecordsError);
  EXPECT_THROW(parse_records("{\"frame\":0}\n", "x.jsonl"), RecordsError);
  try {
    parse_records(header + "0,0,0,0,0,0,0,cruise\n1,x,0,0,0,0,0,cruise\n", "x.csv");
    FAIL();
  } catch (const RecordsError& e) {
    EXPECT_STREQ(e.what(), "x.csv:3: bad value for K");
  }
  EXPECT_EQ(parse_records(header, "x.csv").size(), 0U);
}

}  // namespace
}  // namespace lgmd::io
