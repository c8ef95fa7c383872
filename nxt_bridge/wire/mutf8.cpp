// Modified UTF-8: the JDK's writeUTF bytes, and a strict readUTF.
#include "wire/mutf8.h"

namespace teamd::nxt {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes slice(const std::uint8_t* p, std::size_t n) { return Bytes(p, p + n); }

// Appends the modified UTF-8 of one UTF-16 code unit (the JDK encodes unit by unit).
void put_unit(char16_t c, Bytes& out) {
  if (c >= 0x0001 && c <= 0x007F) {
    out.push_back(static_cast<std::uint8_t>(c));
  } else if (c <= 0x07FF) {  // includes U+0000 -> C0 80
    out.push_back(static_cast<std::uint8_t>(0xC0 | ((c >> 6) & 0x1F)));
    out.push_back(static_cast<std::uint8_t>(0x80 | (c & 0x3F)));
  } else {
    out.push_back(static_cast<std::uint8_t>(0xE0 | ((c >> 12) & 0x0F)));
    out.push_back(static_cast<std::uint8_t>(0x80 | ((c >> 6) & 0x3F)));
    out.push_back(static_cast<std::uint8_t>(0x80 | (c & 0x3F)));
  }
}

std::size_t unit_length(char16_t c) { return (c >= 1 && c <= 0x7F) ? 1 : (c <= 0x7FF ? 2 : 3); }

// Decodes one strict UTF-8 code point at text[i]; advances i. Returns -1 on error.
long next_code_point(std::string_view text, std::size_t& i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = b(i);
  if (lead < 0x80) return text[i++];
  int extra;
  long cp;
  long min;
  if (lead >= 0xC2 && lead <= 0xDF) {
    extra = 1;
    cp = lead & 0x1F;
    min = 0x80;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    extra = 2;
    cp = lead & 0x0F;
    min = 0x800;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    extra = 3;
    cp = lead & 0x07;
    min = 0x10000;
  } else
    return -1;
  if (i + extra >= text.size()) return -1;
  for (int k = 1; k <= extra; ++k) {
    const unsigned char c = b(i + k);
    if ((c & 0xC0) != 0x80) return -1;
    cp = (cp << 6) | (c & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return -1;
  i += extra + 1;
  return cp;
}

}  // namespace

Result<std::u16string> utf8_to_utf16(std::string_view utf8) {
  std::u16string out;
  out.reserve(utf8.size());
  for (std::size_t i = 0; i < utf8.size();) {
    const std::size_t at = i;
    const long cp = next_code_point(utf8, i);
    if (cp < 0) {
      const std::size_t n = std::min<std::size_t>(4, utf8.size() - at);
      return make_error(ErrorKind::invalid_text, "invalid UTF-8 at byte " + std::to_string(at),
                        slice(reinterpret_cast<const std::uint8_t*>(utf8.data()) + at, n));
    }
    if (cp >= 0x10000) {
      out.push_back(static_cast<char16_t>(0xD800 + ((cp - 0x10000) >> 10)));
      out.push_back(static_cast<char16_t>(0xDC00 + ((cp - 0x10000) & 0x3FF)));
    } else {
      out.push_back(static_cast<char16_t>(cp));
    }
  }
  return out;
}

Result<std::string> utf16_to_utf8(std::u16string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    long cp = s[i];
    if (cp >= 0xD800 && cp <= 0xDBFF && i + 1 < s.size() && s[i + 1] >= 0xDC00 &&
        s[i + 1] <= 0xDFFF) {
      cp = 0x10000 + ((cp - 0xD800) << 10) + (s[i + 1] - 0xDC00);
      ++i;
    } else if (cp >= 0xD800 && cp <= 0xDFFF) {
      return make_error(ErrorKind::invalid_text,
                        "unpaired surrogate at UTF-16 unit " + std::to_string(i));
    }
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  return out;
}

Status write_utf16(std::u16string_view text, std::vector<std::uint8_t>& out) {
  std::size_t length = 0;
  for (char16_t c : text) length += unit_length(c);
  if (length > max_utf_bytes) {
    return make_error(ErrorKind::too_long,
                      "writeUTF string of " + std::to_string(length) + " bytes (max 65535)");
  }
  out.reserve(out.size() + 2 + length);
  out.push_back(static_cast<std::uint8_t>(length >> 8));
  out.push_back(static_cast<std::uint8_t>(length & 0xFF));
  for (char16_t c : text) put_unit(c, out);
  return ok_status();
}

Status write_utf(std::string_view utf8, std::vector<std::uint8_t>& out) {
  // Fast path: printable ASCII without NUL is its own modified UTF-8 (all teamd messages).
  bool ascii = utf8.size() <= max_utf_bytes;
  for (char c : utf8) {
    if (c <= 0 || static_cast<unsigned char>(c) >= 0x80) {
      ascii = false;
      break;
    }
  }
  if (ascii) {
    out.push_back(static_cast<std::uint8_t>(utf8.size() >> 8));
    out.push_back(static_cast<std::uint8_t>(utf8.size() & 0xFF));
    out.insert(out.end(), utf8.begin(), utf8.end());
    return ok_status();
  }
  auto units = utf8_to_utf16(utf8);
  if (!units) return units.error();
  return write_utf16(*units, out);
}

Result<std::size_t> mutf8_length(std::string_view utf8) {
  auto units = utf8_to_utf16(utf8);
  if (!units) return units.error();
  std::size_t length = 0;
  for (char16_t c : *units) length += unit_length(c);
  if (length > max_utf_bytes) return make_error(ErrorKind::too_long, "string over 65535 bytes");
  return length;
}

Result<std::u16string> decode_mutf8_utf16(std::span<const std::uint8_t> body) {
  std::u16string out;
  out.reserve(body.size());
  const std::uint8_t* p = body.data();
  const std::size_t n = body.size();
  for (std::size_t i = 0; i < n;) {
    const std::uint8_t lead = p[i];
    const auto here = [&](std::size_t len) { return slice(p + i, std::min(len, n - i)); };
    // Built only on the error paths: this loop is the bridge's hot path.
    const auto at = [i] { return " at byte " + std::to_string(i); };
    if (lead == 0x00) return make_error(ErrorKind::invalid_byte, "raw 00" + at(), here(1));
    if (lead < 0x80) {
      out.push_back(lead);
      ++i;
      continue;
    }
    if (lead < 0xC0)
      return make_error(ErrorKind::lone_continuation, "continuation byte" + at(), here(1));
    if (lead >= 0xF0)
      return make_error(ErrorKind::invalid_byte, "no modified UTF-8 byte starts 1111" + at(),
                        here(1));
    const std::size_t len = lead < 0xE0 ? 2 : 3;
    if (i + len > n) return make_error(ErrorKind::truncated, "character cut off" + at(), here(len));
    for (std::size_t k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) {
        return make_error(ErrorKind::invalid_byte, "bad continuation byte" + at(), here(len));
      }
    }
    char16_t c;
    if (len == 2) {
      c = static_cast<char16_t>(((lead & 0x1F) << 6) | (p[i + 1] & 0x3F));
      // C0 80 is the one legal non-shortest form: it is how U+0000 travels.
      if (c < 0x80 && !(lead == 0xC0 && p[i + 1] == 0x80)) {
        return make_error(ErrorKind::overlong, "overlong 2-byte form" + at(), here(2));
      }
    } else {
      c = static_cast<char16_t>(((lead & 0x0F) << 12) | ((p[i + 1] & 0x3F) << 6) |
                                (p[i + 2] & 0x3F));
      if (c < 0x800) return make_error(ErrorKind::overlong, "overlong 3-byte form" + at(), here(3));
    }
    out.push_back(c);
    i += len;
  }
  // Strict, as the header promises: surrogates must come in high-low pairs.
  for (std::size_t k = 0; k < out.size(); ++k) {
    const char16_t u = out[k];
    if (u < 0xD800 || u > 0xDFFF) continue;
    if (u <= 0xDBFF && k + 1 < out.size() && out[k + 1] >= 0xDC00 && out[k + 1] <= 0xDFFF) {
      ++k;
      continue;
    }
    return make_error(ErrorKind::invalid_byte,
                      "unpaired surrogate at UTF-16 unit " + std::to_string(k),
                      std::vector<std::uint8_t>(body.begin(), body.end()));
  }
  return out;
}

Result<std::string> decode_mutf8(std::span<const std::uint8_t> body) {
  // Fast path: bytes 01..7F are themselves (every teamd and legacy message).
  bool ascii = true;
  for (std::uint8_t b : body) {
    if (b == 0 || b >= 0x80) {
      ascii = false;
      break;
    }
  }
  if (ascii) return std::string(body.begin(), body.end());
  auto units = decode_mutf8_utf16(body);
  if (!units) return units.error();
  auto text = utf16_to_utf8(*units);
  if (!text)
    return make_error(ErrorKind::invalid_byte, text.error().message,
                      std::vector<std::uint8_t>(body.begin(), body.end()));
  return text;
}

Result<std::optional<ReadUtf>> read_utf(std::span<const std::uint8_t> stream) {
  if (stream.size() < 2) return std::optional<ReadUtf>{};
  const std::size_t length = (std::size_t{stream[0]} << 8) | stream[1];
  if (stream.size() < 2 + length) return std::optional<ReadUtf>{};
  auto text = decode_mutf8(stream.subspan(2, length));
  if (!text) return text.error();
  return std::optional<ReadUtf>{ReadUtf{std::move(*text), 2 + length}};
}

}  // namespace teamd::nxt
