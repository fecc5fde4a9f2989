#pragma once
// Text that came from outside the program (file and folder names, exception messages, a
// student's compiler output) made safe to print: no byte of it can move the cursor,
// clear the screen, set a window title (ESC, CSI, OSC) or reorder what follows (bidi
// overrides). Every such string goes through terminal_safe() before a terminal.

#include <cstddef>
#include <string>
#include <string_view>

namespace dgp {

// Length of the valid UTF-8 sequence at text[i], or 0 when there is none: no overlong
// forms, no surrogates, nothing above U+10FFFF (RFC 3629) [O(1)].
inline std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c == 0xE0)
    n = 3, lo = 0xA0;
  else if (c == 0xED)
    n = 3, hi = 0x9F;
  else if (c >= 0xE1 && c <= 0xEF)
    n = 3;
  else if (c == 0xF0)
    n = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3)
    n = 4;
  else if (c == 0xF4)
    n = 4, hi = 0x8F;
  else
    return 0;
  if (i + n > text.size() || byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

namespace detail {

// True for a UTF-8 sequence a terminal acts on: C1 controls (U+0080-U+009F, among them the
// one-byte CSI) and the bidi marks, embeddings, overrides and isolates.
inline bool is_control_sequence(std::string_view s) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  if (s.size() == 2) return b(0) == 0xC2 && b(1) <= 0x9F;
  if (s.size() != 3 || b(0) != 0xE2) return false;
  return (b(1) == 0x80 && (b(2) == 0x8E || b(2) == 0x8F || (b(2) >= 0xAA && b(2) <= 0xAE))) ||
         (b(1) == 0x81 && b(2) >= 0xA6 && b(2) <= 0xA9);
}

}  // namespace detail

// `text` on one line with nothing a terminal would act on: a tab becomes a space; every
// other C0 control (newline, CR, ESC, BEL, ...), DEL, C1 control and bidi control becomes
// '?', and every byte that is not valid UTF-8 becomes U+FFFD; the rest is kept [O(n)].
inline std::string terminal_safe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence_length(text, i);
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (n == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD REPLACEMENT CHARACTER
      ++i;
      continue;
    }
    const std::string_view sequence = text.substr(i, n);
    if (c == '\t')
      out += ' ';
    else if ((n == 1 && (c < 0x20 || c == 0x7F)) || detail::is_control_sequence(sequence))
      out += '?';
    else
      out += sequence;
    i += n;
  }
  return out;
}

// Multi-line outside text as a block of its own: each line terminal_safe() and after
// `prefix` (e.g. "  | "), so no line of it can pass for a line of the program's own
// output; lines end with '\n'. Empty text gives nothing [O(n)].
inline std::string terminal_safe_block(std::string_view text, std::string_view prefix) {
  std::string out;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    out += prefix;
    out += terminal_safe(line);
    out += '\n';
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return out;
}

}  // namespace dgp
