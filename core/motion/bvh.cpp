// BVH reader and writer (see bvh.hpp): a hand-written cursor over the whole text, std::from_chars
// for numbers, no iostreams. Every failure is an Error naming source and line; nothing is trusted.
// Not for: kinematics or any interpretation of the channel values.
#include "core/motion/bvh.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <system_error>

#include "core/io/text_file.hpp"

namespace inbetween {
namespace {

constexpr size_t kMaxQuotedChars = 40;  // longest piece of input echoed back in a message

bool is_line_end(char c) { return c == '\n' || c == '\r'; }
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
bool is_space(char c) { return is_blank(c) || is_line_end(c); }

bool equals_ignore_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

std::string in_quotes(std::string_view s) {
  if (s.size() > kMaxQuotedChars) return "'" + std::string(s.substr(0, kMaxQuotedChars)) + "...'";
  return "'" + std::string(s) + "'";
}

constexpr std::array<std::string_view, 6> kChannelNames = {"Xposition", "Yposition", "Zposition",
                                                           "Xrotation", "Yrotation", "Zrotation"};
constexpr std::array<Channel, 6> kChannelValues = {Channel::Xposition, Channel::Yposition,
                                                   Channel::Zposition, Channel::Xrotation,
                                                   Channel::Yrotation, Channel::Zrotation};

std::optional<Channel> channel_from_name(std::string_view name) {
  for (size_t i = 0; i < kChannelNames.size(); ++i)
    if (equals_ignore_case(name, kChannelNames[i])) return kChannelValues[i];
  return std::nullopt;
}

std::string_view channel_name(Channel c) {
  for (size_t i = 0; i < kChannelValues.size(); ++i)
    if (kChannelValues[i] == c) return kChannelNames[i];
  return "?";
}

// Skips spaces, tabs and whole lines, counting LF, CRLF and a lone CR as one line end each.
const char* skip_whitespace(const char* p, const char* end, long long* line) {
  while (p < end && is_space(*p)) {
    if (*p == '\n' || (*p == '\r' && (p + 1 == end || p[1] != '\n'))) ++*line;
    ++p;
  }
  return p;
}

struct Token {
  std::string_view text;  // empty at end of input
  long long line = 0;
  bool eof() const { return text.empty(); }
};

// One pass over the text. Lines are counted with LF, CRLF and lone CR each ending one line.
class Parser {
 public:
  Parser(std::string_view text, const std::string& source)
      : p_(text.data()), end_(text.data() + text.size()), source_(source) {
    // The line an error "at end of file" names: the last line, as `wc -l` counts them.
    long long terminators = 0;
    for (const char* q = p_; q < end_; ++q)
      if (*q == '\n' || (*q == '\r' && (q + 1 == end_ || q[1] != '\n'))) ++terminators;
    const bool ends_with_terminator = !text.empty() && is_line_end(text.back());
    eof_line_ = std::max(1LL, terminators + (ends_with_terminator ? 0 : 1));
    // A UTF-8 byte order mark is not part of the first keyword.
    if (text.substr(0, 3) == "\xEF\xBB\xBF") p_ += 3;
  }

  Result<Clip> parse(std::vector<std::string>* out_warnings);

 private:
  Error fail(long long line, const std::string& reason) const {
    return Error{source_ + ":" + std::to_string(line) + ": " + reason};
  }
  Error fail_at(const Token& t, const std::string& reason) const {
    return fail(t.eof() ? eof_line_ : t.line, reason);
  }
  static std::string found(const Token& t) { return t.eof() ? "end of file" : in_quotes(t.text); }

  void skip_space() { p_ = skip_whitespace(p_, end_, &line_); }

  // A run of non-space characters; '{' and '}' are tokens of their own.
  Token next() {
    skip_space();
    Token t;
    t.line = line_;
    if (p_ == end_) return t;
    const char* start = p_;
    if (*p_ == '{' || *p_ == '}') {
      ++p_;
    } else {
      while (p_ < end_ && !is_space(*p_) && *p_ != '{' && *p_ != '}') ++p_;
    }
    t.text = std::string_view(start, static_cast<size_t>(p_ - start));
    return t;
  }

  // Matches words of a label such as "Frame Time:" case-insensitively, allowing any blanks
  // (not line ends) between the words and before the ':'. Returns false without an error.
  bool take_label(std::initializer_list<std::string_view> words) {
    skip_space();
    const char* q = p_;
    bool first = true;
    for (std::string_view w : words) {
      if (!first) {
        const char* before = q;
        while (q < end_ && is_blank(*q)) ++q;
        if (q == before && w != ":") return false;
      }
      first = false;
      if (static_cast<size_t>(end_ - q) < w.size()) return false;
      if (!equals_ignore_case(std::string_view(q, w.size()), w)) return false;
      q += w.size();
    }
    p_ = q;
    return true;
  }

  Status expect(std::string_view keyword, const std::string& context) {
    const Token t = next();
    if (t.text == keyword) return Status::ok();
    return fail_at(t, "expected '" + std::string(keyword) + "' " + context + ", found " + found(t));
  }

  Status number(const Token& t, const std::string& what, double* out) const {
    if (t.eof()) return fail_at(t, "expected " + what + ", found end of file");
    const char* b = t.text.data();
    const char* e = b + t.text.size();
    if (*b == '+' && e - b > 1 && b[1] != '-' && b[1] != '+') ++b;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::result_out_of_range)
      return fail_at(t, what + " is out of range: " + in_quotes(t.text));
    if (ec != std::errc() || ptr != e)
      return fail_at(t, what + " is not a number: " + in_quotes(t.text));
    if (!std::isfinite(v)) return fail_at(t, what + " is not finite: " + in_quotes(t.text));
    *out = v;
    return Status::ok();
  }

  Status integer(const Token& t, const std::string& what, long long* out) const {
    if (t.eof()) return fail_at(t, "expected " + what + ", found end of file");
    const char* b = t.text.data();
    const char* e = b + t.text.size();
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || ptr != e)
      return fail_at(t, what + " is not an integer: " + in_quotes(t.text));
    *out = v;
    return Status::ok();
  }

  Status parse_hierarchy(Skeleton* s);
  Status open_joint(Skeleton* s, const Token& keyword, int parent, bool end_site);
  Status parse_offset(Joint* j);
  Status parse_channels(Joint* j);
  Status parse_frames(Clip* clip, long long frames, std::vector<std::string>* out_warnings);

  // A joint block that is open (its '{' read, its '}' not yet).
  struct Open {
    int joint;
    long long line;  // line of its ROOT/JOINT/End keyword
    bool has_offset = false;
    bool has_channels = false;
    bool has_children = false;
  };

  const char* p_;
  const char* end_;
  long long line_ = 1;  // lines can outnumber INT_MAX in a big enough text
  long long eof_line_ = 1;
  int channel_total_ = 0;
  const std::string& source_;
  std::vector<Open> open_;
};

Status Parser::open_joint(Skeleton* s, const Token& keyword, int parent, bool end_site) {
  if (static_cast<int>(open_.size()) >= kBvhMaxDepth)
    return fail_at(keyword, "joints nested deeper than " + std::to_string(kBvhMaxDepth));
  if (static_cast<int>(s->joints.size()) >= kBvhMaxJoints)
    return fail_at(keyword, "more than " + std::to_string(kBvhMaxJoints) + " joints");
  Joint j;
  j.parent = parent;
  j.end_site = end_site;
  j.first_channel = channel_total_;
  if (end_site) {
    if (Status st = expect("Site", "after 'End'"); !st) return st;
    j.name = s->joints[static_cast<size_t>(parent)].name + "_end";
  } else {
    const Token name = next();
    if (name.eof() || name.text == "{" || name.text == "}")
      return fail_at(name, "expected a joint name after " + in_quotes(keyword.text) + ", found " +
                               found(name));
    // The name is the rest of the line (3ds Max Biped writes "JOINT Bip01 L Thigh"), inner
    // blanks kept, trailing ones dropped; a '{' on the same line ends it.
    const char* e = p_;
    while (e < end_ && *e != '\n' && *e != '\r' && *e != '{' && *e != '}') ++e;
    while (e > p_ && is_blank(e[-1])) --e;
    p_ = e;
    j.name = std::string(name.text.data(), static_cast<size_t>(e - name.text.data()));
  }
  if (Status st = expect("{", "after joint " + in_quotes(j.name)); !st) return st;
  if (parent >= 0) open_.back().has_children = true;
  s->joints.push_back(std::move(j));
  open_.push_back(Open{static_cast<int>(s->joints.size()) - 1, keyword.line});
  return Status::ok();
}

Status Parser::parse_offset(Joint* j) {
  double xyz[3];
  for (double& v : xyz)
    if (Status st = number(next(), "OFFSET value of joint " + in_quotes(j->name), &v); !st)
      return st;
  j->offset_cm = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  return Status::ok();
}

Status Parser::parse_channels(Joint* j) {
  const Token count_token = next();
  long long count = 0;
  if (Status st = integer(count_token, "CHANNELS count", &count); !st) return st;
  if (count < 0 || count > 6)
    return fail_at(count_token, "CHANNELS count " + std::to_string(count) + " of joint " +
                                    in_quotes(j->name) + " is not in 0..6");
  j->channels.clear();
  for (long long i = 0; i < count; ++i) {
    const Token t = next();
    if (t.eof()) return fail_at(t, "expected a channel name, found end of file");
    const std::optional<Channel> c = channel_from_name(t.text);
    if (!c) return fail_at(t, "unknown channel name " + in_quotes(t.text));
    if (std::find(j->channels.begin(), j->channels.end(), *c) != j->channels.end())
      return fail_at(t,
                     "channel " + in_quotes(t.text) + " repeated in joint " + in_quotes(j->name));
    j->channels.push_back(*c);
  }
  channel_total_ += static_cast<int>(count);
  return Status::ok();
}

// HIERARCHY, then ROOT blocks until MOTION. Blocks are parsed with an explicit stack (open_),
// so deep nesting costs heap, not native stack, and is bounded by kBvhMaxDepth.
Status Parser::parse_hierarchy(Skeleton* s) {
  if (p_ == end_) return fail(1, "empty file, expected 'HIERARCHY'");
  if (Status st = expect("HIERARCHY", "at the start of a BVH file"); !st) return st;
  for (;;) {
    const Token t = next();
    if (t.text == "MOTION") {
      if (s->joints.empty()) return fail_at(t, "no joints: HIERARCHY has no ROOT");
      return Status::ok();
    }
    if (t.text != "ROOT") return fail_at(t, "expected 'ROOT' or 'MOTION', found " + found(t));
    if (Status st = open_joint(s, t, -1, false); !st) return st;
    while (!open_.empty()) {
      const Token k = next();
      Open& top = open_.back();
      Joint& j = s->joints[static_cast<size_t>(top.joint)];
      if (k.text == "OFFSET") {
        if (top.has_offset) return fail_at(k, "second OFFSET in joint " + in_quotes(j.name));
        top.has_offset = true;
        if (Status st = parse_offset(&j); !st) return st;
      } else if (k.text == "CHANNELS") {
        if (j.end_site) return fail_at(k, "an End Site has no CHANNELS");
        if (top.has_channels) return fail_at(k, "second CHANNELS in joint " + in_quotes(j.name));
        if (top.has_children)
          return fail_at(k, "CHANNELS of joint " + in_quotes(j.name) + " after its child joints");
        top.has_channels = true;
        if (Status st = parse_channels(&j); !st) return st;
      } else if (k.text == "JOINT" || k.text == "End") {
        if (j.end_site) return fail_at(k, "an End Site has no children");
        if (Status st = open_joint(s, k, top.joint, k.text == "End"); !st) return st;
      } else if (k.text == "}") {
        if (!top.has_offset) return fail(top.line, "joint " + in_quotes(j.name) + " has no OFFSET");
        open_.pop_back();
      } else if (k.eof()) {
        return fail_at(k, "file ends inside joint " + in_quotes(j.name) + " (opened at line " +
                              std::to_string(top.line) + ")");
      } else {
        return fail_at(k, "expected OFFSET, CHANNELS, JOINT, End Site or '}' in joint " +
                              in_quotes(j.name) + " (opened at line " + std::to_string(top.line) +
                              "), found " + found(k));
      }
    }
  }
}

// Frame lines: exactly channel_count values each, blank lines skipped. The hot loop of the
// reader: one pointer, std::from_chars, no allocation beyond the matrix itself.
Status Parser::parse_frames(Clip* clip, long long frames, std::vector<std::string>* out_warnings) {
  const long long columns = clip->skeleton.channel_count();
  // A frame of C values needs at least 2C - 1 characters plus a line end, so the text left can
  // hold at most (remaining + 1) / 2C frames: never allocate more than that for a claimed count.
  const long long remaining = end_ - p_;
  const long long fit = columns > 0 ? (remaining + 1) / (2 * columns) : frames;
  long long rows = std::min(frames, fit);
  clip->channels.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(columns));
  double* out = clip->channels.data();

  const char* p = p_;
  const char* const end = end_;
  long long line = line_;
  for (long long frame = 0; frame < frames; ++frame) {
    p = skip_whitespace(p, end, &line);  // to the first value of the next non-blank line
    if (columns == 0) continue;
    if (p == end)
      return fail(eof_line_, "file ends after " + std::to_string(frame) + " of " +
                                 std::to_string(frames) + " frames");
    // The bound says this frame cannot be complete; grow anyway (doubling, driven by frames
    // actually read, never by the claimed count) so the error below names the real problem.
    if (frame == rows) {
      rows = std::min(frames, 2 * rows + 1);
      clip->channels.conservativeResize(static_cast<Eigen::Index>(rows),
                                        static_cast<Eigen::Index>(columns));
      out = clip->channels.data();
    }
    long long k = 0;
    for (;;) {
      while (p < end && is_blank(*p)) ++p;
      if (p == end || is_line_end(*p)) break;
      if (k >= columns) {  // too many values: count them all for the message, store none
        while (p < end && !is_space(*p)) ++p;
        ++k;
        continue;
      }
      const char* b = p;
      if (*b == '+' && end - b > 1 && b[1] != '-' && b[1] != '+') ++b;
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(b, end, v);
      if (ec != std::errc() || (ptr < end && !is_space(*ptr)) || !std::isfinite(v)) {
        const char* token_end = p;
        while (token_end < end && !is_space(*token_end)) ++token_end;
        const std::string_view token(p, static_cast<size_t>(token_end - p));
        const char* why = ec == std::errc::result_out_of_range    ? " is out of range: "
                          : ec == std::errc() && ptr == token_end ? " is not finite: "
                                                                  : " is not a number: ";
        return fail(line, "frame " + std::to_string(frame + 1) + ": value " +
                              std::to_string(k + 1) + why + in_quotes(token));
      }
      out[frame * columns + k] = v;
      p = ptr;
      ++k;
    }
    if (k != columns)
      return fail(line, "frame " + std::to_string(frame + 1) + " has " + std::to_string(k) +
                            " values, expected " + std::to_string(columns) + " (one per channel)");
  }
  clip->channels.conservativeResize(static_cast<Eigen::Index>(frames),
                                    static_cast<Eigen::Index>(columns));

  // Anything left is ignored, with a warning naming the first extra line.
  p = skip_whitespace(p, end, &line);
  if (p < end && out_warnings) {
    int extra = 0;
    bool in_line = false;
    for (const char* q = p; q < end; ++q) {
      if (is_line_end(*q)) {
        in_line = false;
      } else if (!in_line && !is_blank(*q)) {
        in_line = true;
        ++extra;
      }
    }
    out_warnings->push_back(source_ + ":" + std::to_string(line) + ": " + std::to_string(extra) +
                            " extra line(s) after the " + std::to_string(frames) +
                            " declared frames ignored");
  }
  return Status::ok();
}

// Joint::position_channels_add: a non-root joint whose position channels are all (near) 0 in
// every frame while its OFFSET is not. Replacing OFFSET with them would put the joint on its
// parent; the file means "no extra translation". One warning names how many joints.
void mark_additive_position_channels(Clip& clip, const std::string& source, std::vector<std::string>* out_warnings) {
  constexpr double kZeroFraction = 1e-3;  // |value| below this × |OFFSET| counts as 0
  int marked = 0;
  std::string first;
  for (Joint& j : clip.skeleton.joints) {
    const double offset = j.offset_cm.norm();
    if (j.parent < 0 || offset <= 0) continue;
    bool has_position = false, all_zero = true;
    for (size_t c = 0; c < j.channels.size() && all_zero; ++c) {
      if (j.channels[c] != Channel::Xposition && j.channels[c] != Channel::Yposition && j.channels[c] != Channel::Zposition)
        continue;
      has_position = true;
      // A clip without frames has nothing to look at; Eigen's col() of a matrix without rows
      // would add the column's offset to a null data pointer (UBSan under clang).
      if (clip.channels.rows() == 0) continue;
      const auto column = clip.channels.col(j.first_channel + static_cast<Eigen::Index>(c));
      all_zero = column.cwiseAbs().maxCoeff() <= kZeroFraction * offset;
    }
    if (has_position && all_zero) {
      j.position_channels_add = true;
      if (marked++ == 0) first = j.name;
    }
  }
  if (marked && out_warnings)
    out_warnings->push_back(source + ": " + std::to_string(marked) + " joints (" + first +
                            ", ...) have position channels that are 0 in every frame while their OFFSET is not; read "
                            "as additions to OFFSET (MakeHuman's convention), not as the joints' translations");
}

Result<Clip> Parser::parse(std::vector<std::string>* out_warnings) {
  Clip clip;
  clip.source = source_;
  if (Status st = parse_hierarchy(&clip.skeleton); !st) return Error{st.message()};

  if (!take_label({"Frames", ":"})) {
    const Token t = next();
    return fail_at(t, "expected 'Frames:', found " + found(t));
  }
  const Token frames_token = next();
  long long frames = 0;
  if (Status st = integer(frames_token, "frame count", &frames); !st) return Error{st.message()};
  if (frames < 0 || frames > kBvhMaxFrames)
    return fail_at(frames_token, "frame count " + std::to_string(frames) + " is not in 0.." +
                                     std::to_string(kBvhMaxFrames));

  if (!take_label({"Frame", "Time", ":"})) {
    const Token t = next();
    return fail_at(t, "expected 'Frame Time:', found " + found(t));
  }
  const Token time_token = next();
  if (Status st = number(time_token, "frame time", &clip.frame_time_s); !st)
    return Error{st.message()};
  if (!(clip.frame_time_s > 0.0))
    return fail_at(time_token, "frame time " + in_quotes(time_token.text) + " must be > 0");
  while (p_ < end_ && is_blank(*p_)) ++p_;
  if (p_ < end_ && !is_line_end(*p_)) {
    const Token t = next();
    return fail_at(t, "unexpected " + found(t) + " after the frame time");
  }

  if (Status st = parse_frames(&clip, frames, out_warnings); !st) return Error{st.message()};
  mark_additive_position_channels(clip, source_, out_warnings);
  return clip;
}

// ---- writer ----

void append_number(std::string* out, double v) {
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  assert(ec == std::errc());
  out->append(buf, ptr);
}

Status check_writable(const Clip& clip, const std::string& where) {
  const auto& joints = clip.skeleton.joints;
  if (joints.empty()) return Error{where + ": clip has no joints"};
  const long long columns = clip.channels.cols();
  if (columns != clip.skeleton.channel_count())
    return Error{where + ": clip has " + std::to_string(columns) +
                 " channel columns, skeleton has " + std::to_string(clip.skeleton.channel_count()) +
                 " channels"};
  for (size_t i = 0; i < joints.size(); ++i) {
    const Joint& j = joints[i];
    const std::string joint = "joint " + std::to_string(i) + " " + in_quotes(j.name);
    // A name is the rest of its line (read_bvh): blanks inside are kept, but not at its ends, and
    // no line break or brace.
    if (j.name.empty() || is_space(j.name.front()) || is_space(j.name.back()) ||
        std::any_of(j.name.begin(), j.name.end(), [](char c) { return is_line_end(c) || c == '{' || c == '}'; }))
      return Error{where + ": " + joint + " has a name BVH cannot hold"};
    if (j.parent < -1 || j.parent >= static_cast<int>(i))
      return Error{where + ": " + joint + " has parent " + std::to_string(j.parent) +
                   ", not an earlier joint"};
    if (j.channels.size() > 6 ||
        (!j.channels.empty() &&
         (j.first_channel < 0 ||
          j.first_channel + static_cast<long long>(j.channels.size()) > columns)))
      return Error{where + ": " + joint + " has channel columns outside the clip"};
    if (!j.offset_cm.allFinite()) return Error{where + ": " + joint + " has a non-finite OFFSET"};
  }
  if (!(clip.frame_time_s > 0.0) || !std::isfinite(clip.frame_time_s))
    return Error{where + ": frame time must be finite and > 0"};
  if (!clip.channels.allFinite()) return Error{where + ": clip has non-finite channel values"};
  return Status::ok();
}

}  // namespace

Result<Clip> parse_bvh(std::string_view text, const std::string& source,
                       std::vector<std::string>* out_warnings) {
  Parser parser(text, source);
  return parser.parse(out_warnings);
}

Result<Clip> read_bvh(const std::filesystem::path& path, std::vector<std::string>* out_warnings) {
  const std::string source = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) return Error{source + ": file not found"};
  if (std::filesystem::is_directory(status)) return Error{source + ": is a directory, not a file"};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(source.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) return Error{source + ": cannot open: " + std::generic_category().message(errno)};
  std::string text;
  char chunk[1 << 16];
  for (;;) {
    const size_t n = std::fread(chunk, 1, sizeof(chunk), file.get());
    text.append(chunk, n);
    if (n < sizeof(chunk)) break;
  }
  if (std::ferror(file.get()))
    return Error{source + ": cannot read: " + std::generic_category().message(errno)};
  return parse_bvh(text, source, out_warnings);
}

std::string format_bvh(const Clip& clip) {
  assert(check_writable(clip, clip.source).is_ok());
  const auto& joints = clip.skeleton.joints;
  const int n = static_cast<int>(joints.size());
  std::vector<std::vector<int>> children(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    if (joints[static_cast<size_t>(i)].parent >= 0)
      children[static_cast<size_t>(joints[static_cast<size_t>(i)].parent)].push_back(i);

  std::string out;
  out.reserve(static_cast<size_t>(n) * 96 + static_cast<size_t>(clip.channels.size()) * 12 + 64);
  out += "HIERARCHY\n";
  std::vector<int> column_order;  // source column of each written value, in written order
  column_order.reserve(static_cast<size_t>(clip.channels.cols()));

  // Depth-first with an explicit stack: (joint, next child to visit) so '}' is written on exit.
  std::vector<std::pair<int, size_t>> stack;
  auto indent = [&](size_t depth) { out.append(2 * depth, ' '); };
  auto open = [&](int i) {
    const Joint& j = joints[static_cast<size_t>(i)];
    const size_t depth = stack.size();
    const bool as_end_site =
        j.end_site && j.channels.empty() && children[static_cast<size_t>(i)].empty();
    indent(depth);
    if (j.parent < 0) {
      out += "ROOT " + j.name + "\n";
    } else if (as_end_site) {
      out += "End Site\n";
    } else {
      out += "JOINT " + j.name + "\n";
    }
    indent(depth);
    out += "{\n";
    indent(depth + 1);
    out += "OFFSET";
    for (int a = 0; a < 3; ++a) {
      out += ' ';
      append_number(&out, j.offset_cm[a]);
    }
    out += '\n';
    if (!as_end_site) {
      indent(depth + 1);
      out += "CHANNELS " + std::to_string(j.channels.size());
      for (size_t c = 0; c < j.channels.size(); ++c) {
        out += ' ';
        out += channel_name(j.channels[c]);
        column_order.push_back(j.first_channel + static_cast<int>(c));
      }
      out += '\n';
    }
    stack.emplace_back(i, 0);
  };
  for (int r = 0; r < n; ++r) {
    if (joints[static_cast<size_t>(r)].parent >= 0) continue;
    open(r);
    while (!stack.empty()) {
      auto& [i, next_child] = stack.back();
      const auto& kids = children[static_cast<size_t>(i)];
      if (next_child < kids.size()) {
        open(kids[next_child++]);
      } else {
        stack.pop_back();
        indent(stack.size());
        out += "}\n";
      }
    }
  }

  out += "MOTION\nFrames: " + std::to_string(clip.frame_count()) + "\nFrame Time: ";
  append_number(&out, clip.frame_time_s);
  out += '\n';
  for (Eigen::Index f = 0; f < clip.channels.rows(); ++f) {
    const double* row = clip.channels.row(f).data();
    for (size_t c = 0; c < column_order.size(); ++c) {
      if (c > 0) out += ' ';
      append_number(&out, row[column_order[c]]);
    }
    out += '\n';
  }
  return out;
}

Status write_bvh(const Clip& clip, const std::filesystem::path& path) {
  const std::string where = path.string();
  if (Status st = check_writable(clip, where); !st) return st;
  return write_text_file_atomic(path, format_bvh(clip));
}

}  // namespace inbetween
