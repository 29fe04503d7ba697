// mcvt-occlude-sequence: writes a copy of a real tracking sequence (OTB
// layout) in which the target is fully hidden for a stretch of frames, so
// that a tracker's re-detection after a full occlusion can be measured on
// real footage: the failure issue 11 names on footage kept from us (a person
// occluded and found again by NanoTrack alone, a car lost and never found),
// of which ../shared/data holds too few to choose a rule on.
//
// The stretch and the occluder are fixed here, not options, so that a set
// made once is the set (docs/protocol.md, "Occluded copies"):
// - the frames from floor(0.4 N) for clamp(round(0.15 N), 8, 30) frames, N
//   the ground truth's lines;
// - the occluder is the bounding box of the target's boxes over those frames,
//   grown on each side by a quarter of their mean larger side, a still object
//   in front of the camera: its texture is the first frame's pixels beside
//   it (right, left, below, above: the first that lies inside the frame);
// - the truth of the occluded frames is NaN (not scored), elsewhere it is
//   unchanged; the other frames are copied byte for byte, the occluded ones
//   written by OpenCV at JPEG quality 95.
//
// SRC is one sequence folder (it has img/) or a folder of them, one or two
// levels down (../shared/data); OUT mirrors it.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr double kStartFraction = 0.4;
constexpr double kLengthFraction = 0.15;
constexpr int kMinLength = 8, kMaxLength = 30;
constexpr double kGrowth = 0.25;

struct Box {
  double x, y, w, h;
  std::string line;  // as read, written back unchanged
  bool absent () const { return !(std::isfinite (x) && std::isfinite (y) && w > 0 && h > 0); }
};

struct Stretch {
  int first, length;
};

std::runtime_error error (const fs::path &path, const std::string &what)
{
  return std::runtime_error (path.string () + ": " + what);
}

// One x,y,w,h box per line, comma or white-space separated; NaN where the
// target is absent.
std::vector<Box> read_truth (const fs::path &path)
{
  std::ifstream in (path);
  if (!in)
    throw error (path, "cannot be read");
  std::vector<Box> boxes;
  std::string line;
  while (std::getline (in, line)) {
    std::string spaced = line;
    std::replace (spaced.begin (), spaced.end (), ',', ' ');
    std::istringstream fields (spaced);
    std::string f[4];
    if (!(fields >> f[0] >> f[1] >> f[2] >> f[3]))
      throw error (path, "line " + std::to_string (boxes.size () + 1) + " is not x,y,w,h");
    double v[4];
    for (int i = 0; i < 4; i++) {
      std::size_t used = 0;
      try {
        v[i] = std::stod (f[i], &used);
      } catch (const std::exception &) {
        used = 0;
      }
      if (used != f[i].size ())
        throw error (path, "line " + std::to_string (boxes.size () + 1) + ": '" + f[i] + "' is not a number");
    }
    boxes.push_back ({ v[0], v[1], v[2], v[3], line });
  }
  if (boxes.empty ())
    throw error (path, "no boxes");
  return boxes;
}

void write_truth (const fs::path &path, const std::vector<Box> &boxes, const Stretch &hidden)
{
  std::ofstream out (path);
  for (std::size_t i = 0; i < boxes.size (); i++) {
    if ((int) i >= hidden.first && (int) i < hidden.first + hidden.length)
      out << "NaN,NaN,NaN,NaN\n";
    else
      out << boxes[i].line << '\n';
  }
  if (!out)
    throw error (path, "cannot be written");
}

// The frames of img/ in the order the benchmark reads them: by number, then
// by name.
std::vector<fs::path> list_frames (const fs::path &img)
{
  std::vector<fs::path> frames;
  for (const auto &entry : fs::directory_iterator (img)) {
    std::string ext = entry.path ().extension ().string ();
    std::transform (ext.begin (), ext.end (), ext.begin (), ::tolower);
    if (entry.is_regular_file () && (ext == ".jpg" || ext == ".jpeg"))
      frames.push_back (entry.path ());
  }
  auto number = [] (const fs::path &p) {
    std::string digits;
    for (char c : p.stem ().string ())
      if (c >= '0' && c <= '9')
        digits += c;
    return digits.empty () ? -1L : std::stol (digits);
  };
  std::sort (frames.begin (), frames.end (), [&] (const fs::path &a, const fs::path &b) {
    long na = number (a), nb = number (b);
    return na != nb ? na < nb : a.filename () < b.filename ();
  });
  return frames;
}

Stretch hidden_stretch (int n)
{
  int length = std::clamp ((int) std::lround (kLengthFraction * n), kMinLength, kMaxLength);
  int first = (int) std::floor (kStartFraction * n);
  return { first, std::min (length, n - first) };
}

// The box over the target's boxes of the stretch, grown by a quarter of
// their mean larger side, clipped to the frame; empty if the target is
// absent throughout.
cv::Rect occluder (const std::vector<Box> &truth, const Stretch &s, cv::Size frame)
{
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL, side = 0;
  int present = 0;
  for (int i = s.first; i < s.first + s.length; i++) {
    const Box &b = truth[i];
    if (b.absent ())
      continue;
    x0 = std::min (x0, b.x), y0 = std::min (y0, b.y);
    x1 = std::max (x1, b.x + b.w), y1 = std::max (y1, b.y + b.h);
    side += std::max (b.w, b.h);
    present++;
  }
  if (!present)
    return {};
  double grow = kGrowth * side / present;
  cv::Rect r (cv::Point ((int) std::floor (x0 - grow), (int) std::floor (y0 - grow)),
      cv::Point ((int) std::ceil (x1 + grow), (int) std::ceil (y1 + grow)));
  return r & cv::Rect (cv::Point (0, 0), frame);
}

// Where the occluder's texture comes from: beside it, inside the frame.
bool texture_source (const cv::Rect &r, cv::Size frame, cv::Rect *source)
{
  const cv::Point shifts[] = { { r.width, 0 }, { -r.width, 0 }, { 0, r.height }, { 0, -r.height } };
  const cv::Rect whole (cv::Point (0, 0), frame);
  for (const cv::Point &shift : shifts) {
    cv::Rect s = r + shift;
    if ((s & whole) == s) {
      *source = s;
      return true;
    }
  }
  return false;
}

cv::Mat read_frame (const fs::path &path)
{
  cv::Mat im = cv::imread (path.string (), cv::IMREAD_COLOR);
  if (im.empty ())
    throw error (path, "cannot be decoded");
  return im;
}

// Writes the occluded copy of one sequence; false (and why, on stderr) when
// it has no occluder that fits.
bool occlude_sequence (const fs::path &src, const fs::path &out)
{
  std::vector<Box> truth = read_truth (src / "groundtruth_rect.txt");
  std::vector<fs::path> frames = list_frames (src / "img");
  if (frames.size () < truth.size ())
    throw error (src / "img", std::to_string (frames.size ()) + " frames for "
        + std::to_string (truth.size ()) + " ground-truth lines");
  Stretch hidden = hidden_stretch ((int) truth.size ());
  cv::Mat first = read_frame (frames[hidden.first]);
  cv::Rect r = occluder (truth, hidden, first.size ()), source;
  if (r.empty () || !texture_source (r, first.size (), &source)) {
    std::fprintf (stderr, "mcvt-occlude-sequence: %s left out: no occluder fits beside the target\n",
        src.c_str ());
    return false;
  }
  cv::Mat texture = first (source).clone ();

  fs::create_directories (out / "img");
  for (const fs::path &stale : list_frames (out / "img"))
    fs::remove (stale);
  for (std::size_t i = 0; i < frames.size (); i++) {
    fs::path to = out / "img" / frames[i].filename ();
    if ((int) i < hidden.first || (int) i >= hidden.first + hidden.length) {
      fs::copy_file (frames[i], to);
      continue;
    }
    cv::Mat im = read_frame (frames[i]);
    texture.copyTo (im (r));
    if (!cv::imwrite (to.string (), im, { cv::IMWRITE_JPEG_QUALITY, 95 }))
      throw error (to, "cannot be written");
  }
  write_truth (out / "groundtruth_rect.txt", truth, hidden);
  if (fs::exists (src / "attributes.txt"))
    fs::copy_file (src / "attributes.txt", out / "attributes.txt");
  std::printf ("%s: frames %d-%d hidden under %dx%d+%d+%d\n", out.c_str (), hidden.first + 1,
      hidden.first + hidden.length, r.width, r.height, r.x, r.y);
  return true;
}

bool is_sequence (const fs::path &p)
{
  return fs::is_directory (p / "img");
}

// Every sequence folder at SRC, one or two levels down, sorted.
std::vector<fs::path> find_sequences (const fs::path &src)
{
  if (is_sequence (src))
    return { "" };
  std::vector<fs::path> found;
  for (const auto &a : fs::directory_iterator (src)) {
    if (!a.is_directory ())
      continue;
    if (is_sequence (a.path ())) {
      found.push_back (a.path ().filename ());
      continue;
    }
    for (const auto &b : fs::directory_iterator (a.path ()))
      if (b.is_directory () && is_sequence (b.path ()))
        found.push_back (a.path ().filename () / b.path ().filename ());
  }
  std::sort (found.begin (), found.end ());
  if (found.empty ())
    throw error (src, "no sequence folder (one with img/) here or one or two levels down");
  return found;
}

int usage (FILE *to)
{
  std::fprintf (to,
      "usage: mcvt-occlude-sequence SRC OUT\n"
      "Copies the sequence (or every sequence one or two levels down) at SRC to OUT\n"
      "with the target fully hidden by a still occluder from 40 %% of its frames on,\n"
      "for 15 %% of them (8 to 30 frames), the truth NaN there.\n");
  return to == stdout ? 0 : 2;
}

}  // namespace

int main (int argc, char **argv)
{
  if (argc == 2 && (std::string (argv[1]) == "-h" || std::string (argv[1]) == "--help"))
    return usage (stdout);
  if (argc != 3)
    return usage (stderr);
  fs::path src = argv[1], out = argv[2];
  try {
    if (!fs::is_directory (src))
      throw error (src, "not a folder");
    if (fs::weakly_canonical (out) == fs::weakly_canonical (src))
      throw error (out, "is SRC itself");
    int written = 0, left_out = 0;
    for (const fs::path &seq : find_sequences (src))
      (occlude_sequence (seq.empty () ? src : src / seq, seq.empty () ? out : out / seq)
          ? written : left_out)++;
    std::printf ("%d sequences written, %d left out\n", written, left_out);
    return written ? 0 : 1;
  } catch (const std::exception &e) {
    std::fprintf (stderr, "mcvt-occlude-sequence: %s\n", e.what ());
    return 1;
  }
}
