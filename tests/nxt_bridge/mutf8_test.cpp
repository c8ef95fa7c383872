// Modified UTF-8: byte-identical to the JDK for every row of mutf8-packet-vectors.tsv, strict
// on malformed input.
#include "wire/mutf8.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "wire/message_codec.h"
#include "wire/packet.h"

namespace teamd::nxt {
namespace {

using Bytes = std::vector<std::uint8_t>;

// The rows of /work/shared/reference/mutf8-packet-vectors.tsv (JDK output), embedded so the
// test needs nothing outside the repository.
constexpr const char* vector_rows = R"(empty	-	00 00	02 00 00 00
ascii_a1	U+0061 U+0031	00 02 61 31	04 00 00 02 61 31
done	U+0064 U+006F U+006E U+0065	00 04 64 6F 6E 65	06 00 00 04 64 6F 6E 65
end	U+0065 U+006E U+0064	00 03 65 6E 64	05 00 00 03 65 6E 64
legacy_found	U+0031 U+003B U+0035 U+0037 U+003B U+0031 U+0032 U+0033 U+003B U+0052 U+0065 U+0064	00 0C 31 3B 35 37 3B 31 32 33 3B 52 65 64	0E 00 00 0C 31 3B 35 37 3B 31 32 33 3B 52 65 64
legacy_found_float	U+0032 U+003B U+0032 U+0035 U+002E U+0035 U+003B U+0031 U+0034 U+002E U+0037 U+003B U+004E U+0061 U+0076 U+0079	00 10 32 3B 32 35 2E 35 3B 31 34 2E 37 3B 4E 61 76 79	12 00 00 10 32 3B 32 35 2E 35 3B 31 34 2E 37 3B 4E 61 76 79
nul	U+0000	00 02 C0 80	04 00 00 02 C0 80
latin1	U+00E9	00 02 C3 A9	04 00 00 02 C3 A9
euro	U+20AC	00 03 E2 82 AC	05 00 00 03 E2 82 AC
emoji	U+1F600	00 06 ED A0 BD ED B8 80	08 00 00 06 ED A0 BD ED B8 80
mixed	U+0000 U+00E9 U+20AC U+1F600	00 0D C0 80 C3 A9 E2 82 AC ED A0 BD ED B8 80	0F 00 00 0D C0 80 C3 A9 E2 82 AC ED A0 BD ED B8 80
u07ff	U+07FF	00 02 DF BF	04 00 00 02 DF BF
u0800	U+0800	00 03 E0 A0 80	05 00 00 03 E0 A0 80
uffff	U+FFFF	00 03 EF BF BF	05 00 00 03 EF BF BF
)";

struct Vector {
  std::string name;
  std::u16string units;
  Bytes utf;
  Bytes packet;
};

Bytes parse_hex(const std::string& text) {
  Bytes out;
  std::istringstream in(text);
  std::string b;
  while (in >> b) out.push_back(static_cast<std::uint8_t>(std::stoul(b, nullptr, 16)));
  return out;
}

std::u16string parse_code_points(const std::string& text) {
  std::u16string out;
  if (text == "-") return out;
  std::istringstream in(text);
  std::string cp;
  while (in >> cp) {
    const unsigned long v = std::stoul(cp.substr(2), nullptr, 16);
    if (v >= 0x10000) {
      out.push_back(static_cast<char16_t>(0xD800 + ((v - 0x10000) >> 10)));
      out.push_back(static_cast<char16_t>(0xDC00 + ((v - 0x10000) & 0x3FF)));
    } else {
      out.push_back(static_cast<char16_t>(v));
    }
  }
  return out;
}

std::vector<Vector> parse_vectors(std::istream& in) {
  std::vector<Vector> out;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cols;
    std::istringstream row(line);
    std::string col;
    while (std::getline(row, col, '\t')) cols.push_back(col);
    if (cols.size() < 4 || cols[3] == "-") continue;  // the writeInt row has no string
    out.push_back({cols[0], parse_code_points(cols[1]), parse_hex(cols[2]), parse_hex(cols[3])});
  }
  return out;
}

std::vector<Vector> embedded_vectors() {
  std::istringstream in(vector_rows);
  return parse_vectors(in);
}

TEST(Mutf8, EmbeddedVectorsMatchTheSharedFileWhenPresent) {
  std::ifstream file("/work/shared/reference/mutf8-packet-vectors.tsv");
  if (!file) GTEST_SKIP() << "shared reference not present";
  auto from_file = parse_vectors(file);
  auto embedded = embedded_vectors();
  ASSERT_EQ(from_file.size(), embedded.size());
  for (std::size_t i = 0; i < embedded.size(); ++i) {
    EXPECT_EQ(from_file[i].utf, embedded[i].utf) << embedded[i].name;
    EXPECT_EQ(from_file[i].packet, embedded[i].packet) << embedded[i].name;
  }
}

TEST(Mutf8, WriteUtfIsByteIdenticalToTheJdkForEveryVector) {
  auto vectors = embedded_vectors();
  ASSERT_EQ(vectors.size(), 14u);
  for (const auto& v : vectors) {
    Bytes from_utf16;
    ASSERT_TRUE(write_utf16(v.units, from_utf16)) << v.name;
    EXPECT_EQ(from_utf16, v.utf) << v.name;
    auto utf8 = utf16_to_utf8(v.units);
    ASSERT_TRUE(utf8) << v.name;
    Bytes from_utf8;
    ASSERT_TRUE(write_utf(*utf8, from_utf8)) << v.name;
    EXPECT_EQ(from_utf8, v.utf) << v.name;
    Bytes packet;
    ASSERT_TRUE(encode_message(*utf8, pc_max_payload, packet)) << v.name;
    EXPECT_EQ(packet, v.packet) << v.name;
  }
}

TEST(Mutf8, ReadUtfDecodesEveryVectorBack) {
  for (const auto& v : embedded_vectors()) {
    auto read = read_utf(v.utf);
    ASSERT_TRUE(read) << v.name << ": " << read.error().describe();
    ASSERT_TRUE(read->has_value()) << v.name;
    EXPECT_EQ((*read)->consumed, v.utf.size());
    EXPECT_EQ(*utf8_to_utf16((*read)->text), v.units) << v.name;
    MessageDecoder decoder;
    std::vector<std::string> messages;
    ASSERT_TRUE(decoder.feed(v.packet, messages)) << v.name;
    ASSERT_EQ(messages.size(), 1u) << v.name;
    EXPECT_EQ(messages[0], (*read)->text);
  }
}

TEST(Mutf8, BigEndianIntAndFloatMatchTheJdkRow) {
  // writeInt(0x01020304) + writeFloat(25.5) -> 01 02 03 04 41 CC 00 00: only the packet header
  // is little-endian.
  const float f = 25.5f;
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  const Bytes expected = parse_hex("01 02 03 04 41 CC 00 00");
  Bytes got{1, 2, 3, 4};
  for (int s = 24; s >= 0; s -= 8) got.push_back(static_cast<std::uint8_t>(bits >> s));
  EXPECT_EQ(got, expected);
}

struct Malformed {
  const char* name;
  Bytes body;
  ErrorKind kind;
};

TEST(Mutf8, MalformedBodiesAreRejectedWithTheOffendingBytes) {
  const std::vector<Malformed> cases = {
      {"truncated two-byte", {0x61, 0xC3}, ErrorKind::truncated},
      {"truncated three-byte", {0xE2, 0x82}, ErrorKind::truncated},
      {"overlong A", {0xC1, 0x81}, ErrorKind::overlong},
      {"overlong slash", {0xC0, 0xAF}, ErrorKind::overlong},
      {"overlong three-byte NUL", {0xE0, 0x80, 0x80}, ErrorKind::overlong},
      {"overlong three-byte U+07FF", {0xE0, 0x9F, 0xBF}, ErrorKind::overlong},
      {"four-byte form", {0xF0, 0x9F, 0x98, 0x80}, ErrorKind::invalid_byte},
      {"FF", {0xFF}, ErrorKind::invalid_byte},
      {"raw NUL", {0x61, 0x00}, ErrorKind::invalid_byte},
      {"bad continuation", {0xC3, 0x41}, ErrorKind::invalid_byte},
      {"lone continuation", {0x80}, ErrorKind::lone_continuation},
      {"lone continuation after ascii", {0x61, 0xBF}, ErrorKind::lone_continuation},
      {"unpaired high surrogate", {0xED, 0xA0, 0xBD}, ErrorKind::invalid_byte},
      {"unpaired low surrogate", {0xED, 0xB8, 0x80, 0x61}, ErrorKind::invalid_byte},
  };
  for (const auto& c : cases) {
    auto r = decode_mutf8(c.body);
    ASSERT_FALSE(r) << c.name;
    EXPECT_EQ(r.error().kind, c.kind) << c.name << ": " << r.error().describe();
    EXPECT_FALSE(r.error().bytes.empty()) << c.name;
  }
}

TEST(Mutf8, ReadUtfWaitsForAWholeStringAndReportsTheFailingOne) {
  const Bytes partial{0x00, 0x04, 'd', 'o'};
  auto r = read_utf(partial);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->has_value());
  MessageDecoder decoder;
  std::vector<std::string> messages;
  const Bytes bad{0x04, 0x00, 0x00, 0x02, 0xC0, 0xAF};
  auto st = decoder.feed(bad, messages);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().kind, ErrorKind::overlong);
  EXPECT_EQ(st.error().bytes, (Bytes{0x00, 0x02, 0xC0, 0xAF}));
  EXPECT_FALSE(decoder.feed(Bytes{0x01, 0x00, 0x61}, messages)) << "errors are sticky";
}

TEST(Mutf8, MoreThan65535EncodedBytesIsAnError) {
  Bytes out;
  EXPECT_TRUE(write_utf(std::string(65535, 'x'), out));
  EXPECT_EQ(out.size(), 65537u);
  out.clear();
  auto r = write_utf(std::string(65536, 'x'), out);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind, ErrorKind::too_long);
  EXPECT_TRUE(out.empty());
  // 21846 x U+20AC is 65538 bytes although only 21846 UTF-16 units.
  std::u16string euros(21846, u'\u20AC');
  EXPECT_FALSE(write_utf16(euros, out));
  // NUL doubles: 32768 x U+0000 is 65536 bytes.
  EXPECT_FALSE(write_utf16(std::u16string(32768, u'\0'), out));
}

TEST(Mutf8, InvalidUtf8TextIsRefusedByTheEncoder) {
  Bytes out;
  for (std::string bad : {std::string("\xC3"), std::string("\xC0\x80"), std::string("\xED\xA0\x80"),
                          std::string("\xF4\x90\x80\x80"), std::string("\x80")}) {
    auto r = write_utf(bad, out);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, ErrorKind::invalid_text);
  }
}

}  // namespace
}  // namespace teamd::nxt
