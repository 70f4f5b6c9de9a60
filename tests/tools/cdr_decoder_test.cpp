// The XCDR decoder (tecs::cdr::CdrDecoder) on samples built byte by byte, with the offsets
// the OMG rules give worked out by hand in the comments; refusals name the byte and the field.
// (cdr_cyclone_test.cpp checks it against what Cyclone DDS itself serializes.)
#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "tecs/cdr/cdr_decoder.hpp"

namespace tecs::cdr {
namespace {

// Bytes of a sample: the 4-byte header, then the body written at hand-chosen offsets.
struct Bytes {
  std::vector<std::byte> b;
  bool little = true;
  explicit Bytes(std::uint8_t encoding, bool le) : little(le) { b = {std::byte{0}, std::byte{encoding}, std::byte{0}, std::byte{0}}; }
  //! Puts v at body offset `at` (zero padding before it).
  template <typename T>
  Bytes& at(std::size_t at_body, T v) {
    const std::size_t at_sample = at_body + 4;
    EXPECT_GE(at_sample, b.size()) << "overlapping write at body offset " << at_body;
    b.resize(at_sample, std::byte{0});
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));
    if (little != (std::endian::native == std::endian::little)) std::reverse(raw, raw + sizeof(T));
    for (unsigned char c : raw) b.push_back(std::byte{c});
    return *this;
  }
  Bytes& text(std::size_t at_body, const std::string& s) {
    at<std::uint32_t>(at_body, static_cast<std::uint32_t>(s.size() + 1));
    for (char c : s) b.push_back(std::byte(static_cast<unsigned char>(c)));
    b.push_back(std::byte{0});
    return *this;
  }
  Bytes& pad_to(std::size_t body_size) {
    b.resize(body_size + 4, std::byte{0});
    return *this;
  }
};

const char* kIdl = R"(
  module t {
    enum Mode { IDLE, RUN };
    @final struct Inner { short s; double d; };
    @final struct Mixed {
      boolean b; double d; octet o; long l; short s; long long ll;
    };
    @final struct Rich {
      string name;
      sequence<double> v;
      double arr[2];
      Inner inner;
      sequence<Inner> items;
      Mode mode;
      char c;
      unsigned long long big;
      float f;
    };
  };
)";

IdlSchema schema() { return IdlSchema::parse(kIdl, "t.idl"); }

std::string error_of(const CdrDecoder& d, const std::vector<std::byte>& sample) {
  try {
    d.decode(sample);
  } catch (const DecodeError& e) {
    return e.what();
  }
  return "(no error)";
}

// XCDR1: each primitive aligned to its size from the body's start.
//   b@0 (1), pad 1-7, d@8 (8), o@16 (1), pad 17-19, l@20 (4), s@24 (2), pad 26-31, ll@32 (8): 40 bytes.
std::vector<std::byte> mixed_xcdr1(bool little) {
  Bytes x(little ? 0x01 : 0x00, little);
  x.at<std::uint8_t>(0, 1).at<double>(8, -2.5).at<std::uint8_t>(16, 200).at<std::int32_t>(20, -70000).at<std::int16_t>(24, -3);
  x.at<std::int64_t>(32, -1234567890123LL);
  return x.b;
}

void expect_mixed(const std::vector<Field>& f) {
  ASSERT_EQ(f.size(), 6u);
  EXPECT_EQ(f[0].path, "b");
  EXPECT_TRUE(f[0].value.b);
  EXPECT_EQ(f[1].path, "d");
  EXPECT_EQ(f[1].value.d, -2.5);
  EXPECT_EQ(f[2].value.u, 200u);
  EXPECT_EQ(f[3].value.i, -70000);
  EXPECT_EQ(f[4].value.i, -3);
  EXPECT_EQ(f[5].path, "ll");
  EXPECT_EQ(f[5].value.i, -1234567890123LL);
}

TEST(CdrDecoder, AlignsEachPrimitiveToItsSizeFromTheBodyStart) {
  const CdrDecoder d(schema(), "t::Mixed");
  const auto le = mixed_xcdr1(true);
  ASSERT_EQ(le.size(), 44u);
  expect_mixed(d.decode(le));
  expect_mixed(d.decode(mixed_xcdr1(false)));  // 00 00: big-endian
}

// PLAIN_CDR2 (00 07): 8-byte primitives align to 4.
//   b@0, pad 1-3, d@4, o@12, pad 13-15, l@16, s@20, pad 22-23, ll@24: 32 bytes.
TEST(CdrDecoder, Xcdr2AlignsEightByteValuesToFour) {
  const CdrDecoder d(schema(), "t::Mixed");
  Bytes x(0x07, true);
  x.at<std::uint8_t>(0, 1).at<double>(4, -2.5).at<std::uint8_t>(12, 200).at<std::int32_t>(16, -70000).at<std::int16_t>(20, -3);
  x.at<std::int64_t>(24, -1234567890123LL);
  ASSERT_EQ(x.b.size(), 36u);
  expect_mixed(d.decode(x.b));
}

// Rich, XCDR1 little-endian:
//   name: len@0 = 4, "abc\0" @4-7
//   v: count@8 = 2, elements @16, @24 (8-aligned: no pad after the count at 12? 12 -> 16)
//   arr[2] @32, @40
//   inner.s @48, inner.d @56
//   items: count@64 = 1, items[0].s @68, items[0].d @72
//   mode @80 (uint32), c @84, big @88, f @96: 100 bytes.
TEST(CdrDecoder, DecodesStringsSequencesArraysNestedStructsAndEnums) {
  const CdrDecoder d(schema(), "t::Rich");
  Bytes x(0x01, true);
  x.text(0, "abc").at<std::uint32_t>(8, 2).at<double>(16, 1.5).at<double>(24, -0.25);
  x.at<double>(32, 10.0).at<double>(40, 20.0).at<std::int16_t>(48, 7).at<double>(56, 3.75);
  x.at<std::uint32_t>(64, 1).at<std::int16_t>(68, -9).at<double>(72, 1e300);
  x.at<std::uint32_t>(80, 1).at<char>(84, 'Z').at<std::uint64_t>(88, 18446744073709551615ULL).at<float>(96, 0.5f);
  const auto f = d.decode(x.b);
  std::vector<std::string> paths;
  paths.reserve(f.size());
  for (const auto& fl : f) paths.push_back(fl.path);
  EXPECT_EQ(paths, (std::vector<std::string>{"name", "v[0]", "v[1]", "arr[0]", "arr[1]", "inner.s", "inner.d", "items[0].s", "items[0].d",
                                             "mode", "c", "big", "f"}));
  EXPECT_EQ(f[0].value.s, "abc");
  EXPECT_EQ(f[2].value.d, -0.25);
  EXPECT_EQ(f[4].value.d, 20.0);
  EXPECT_EQ(f[6].value.d, 3.75);
  EXPECT_EQ(f[7].value.i, -9);
  EXPECT_EQ(f[8].value.d, 1e300);
  EXPECT_EQ(f[9].value.i, 1);
  EXPECT_EQ(f[10].value.s, "Z");
  EXPECT_EQ(f[11].value.u, 18446744073709551615ULL);
  EXPECT_EQ(f[12].value.d, 0.5);
  EXPECT_EQ(f[8].value.to_string(), "1.0000000000000001e+300");  // 17 digits: reads back to the same double
}

TEST(CdrDecoder, AnEmptySequenceAndAnEmptyStringTakeOnlyTheirLengths) {
  const CdrDecoder d(schema(), "t::Rich");
  Bytes x(0x01, true);
  // name "" @0 (len 1, NUL @4), v count 0 @8, arr @16, @24, inner.s @32, inner.d @40, items count 0 @48,
  // mode @52, c @56, big @64, f @72.
  x.text(0, "").at<std::uint32_t>(8, 0).at<double>(16, 1).at<double>(24, 2).at<std::int16_t>(32, 3).at<double>(40, 4);
  x.at<std::uint32_t>(48, 0).at<std::uint32_t>(52, 0).at<char>(56, 'a').at<std::uint64_t>(64, 5).at<float>(72, 6.0f);
  const auto f = d.decode(x.b);
  ASSERT_EQ(f.size(), 9u);
  EXPECT_EQ(f[0].value.s, "");
  EXPECT_EQ(f[1].path, "arr[0]");
}

TEST(CdrDecoder, RefusalsNameTheByteAndTheField) {
  const CdrDecoder d(schema(), "t::Mixed");
  auto sample = mixed_xcdr1(true);
  sample.resize(4 + 11);  // cut inside d (body 8-15)
  EXPECT_EQ(error_of(d, sample), "byte 12 of 15: field d: double needs 8 bytes, only 3 remain");

  sample = mixed_xcdr1(true);
  sample[4] = std::byte{2};
  EXPECT_EQ(error_of(d, sample), "byte 4 of 44: field b: boolean byte is 2, expected 0 or 1");

  sample = mixed_xcdr1(true);
  sample.resize(sample.size() + 8, std::byte{0});
  EXPECT_EQ(error_of(d, sample), "byte 44 of 52: 8 bytes left after the last member of t::Mixed (the schema does not describe the sample)");

  sample = mixed_xcdr1(true);
  sample[1] = std::byte{0x03};
  EXPECT_EQ(error_of(d, sample),
            "byte 0: encapsulation 00 03 is not CDR (00 00/00 01) or PLAIN_CDR2 (00 06/00 07); parameter lists and delimited CDR are not "
            "supported");
  EXPECT_EQ(error_of(d, std::vector<std::byte>(3)), "byte 0 of 3: the sample is shorter than its 4-byte encapsulation header");

  const CdrDecoder r(schema(), "t::Rich");
  Bytes x(0x01, true);
  x.text(0, "abc").at<std::uint32_t>(8, 1000000);
  EXPECT_EQ(error_of(r, x.b), "byte 12 of 16: field v: sequence length 1000000 exceeds the 0 bytes that remain");
  Bytes y(0x01, true);
  y.at<std::uint32_t>(0, 3).at<char>(4, 'a').at<char>(5, 'b').at<char>(6, 'c');
  EXPECT_EQ(error_of(r, y.b), "byte 10 of 11: field name: string is not NUL-terminated");
  Bytes z(0x01, true);
  z.text(0, "").at<std::uint32_t>(8, 0).at<double>(16, 1).at<double>(24, 2).at<std::int16_t>(32, 3).at<double>(40, 4);
  z.at<std::uint32_t>(48, 0).at<std::uint32_t>(52, 9);
  EXPECT_EQ(error_of(r, z.b), "byte 56 of 60: field mode: enum t::Mode value 9 is out of range (2 enumerators)");

  EXPECT_THROW(CdrDecoder(schema(), "t::Nope"), SchemaError);
}

TEST(CdrDecoder, ReadsTheStampInTheHeadersByteOrder) {
  Bytes le(0x01, true);
  le.at<std::int64_t>(0, 42).at<std::int64_t>(8, 4'200'000'000LL);
  EXPECT_EQ(read_stamp(le.b).tick, 42);
  EXPECT_EQ(read_stamp(le.b).time_ns, 4'200'000'000LL);
  Bytes be(0x00, false);
  be.at<std::int64_t>(0, 42).at<std::int64_t>(8, 4'200'000'000LL);
  EXPECT_EQ(read_stamp(be.b).tick, 42);
  EXPECT_EQ(read_stamp(be.b).time_ns, 4'200'000'000LL);
  EXPECT_THROW(read_stamp(std::vector<std::byte>(12)), DecodeError);
}

}  // namespace
}  // namespace tecs::cdr
