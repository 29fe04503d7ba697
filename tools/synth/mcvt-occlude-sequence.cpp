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
#include "otb-sequence.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using otb::Box;
using otb::error;

namespace {

constexpr double kStartFraction = 0.4;
constexpr double kLengthFraction = 0.15;
constexpr int kMinLength = 8, kMaxLength = 30;
constexpr double kGrowth = 0.25;

struct Stretch {
  int first, length;
};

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

// Writes the occluded copy of one sequence; false (and why, on stderr) when
// it has no occluder that fits.
bool occlude_sequence (const fs::path &src, const fs::path &out)
{
  std::vector<Box> truth = otb::read_truth (src / "groundtruth_rect.txt");
  std::vector<fs::path> frames = otb::list_frames (src / "img");
  if (frames.size () < truth.size ())
    throw error (src / "img", std::to_string (frames.size ()) + " frames for "
        + std::to_string (truth.size ()) + " ground-truth lines");
  Stretch hidden = hidden_stretch ((int) truth.size ());
  cv::Mat first = otb::read_frame (frames[hidden.first]);
  cv::Rect r = occluder (truth, hidden, first.size ()), source;
  if (r.empty () || !texture_source (r, first.size (), &source)) {
    std::fprintf (stderr, "mcvt-occlude-sequence: %s left out: no occluder fits beside the target\n",
        src.c_str ());
    return false;
  }
  cv::Mat texture = first (source).clone ();

  otb::make_frame_folder (out);
  for (std::size_t i = 0; i < frames.size (); i++) {
    fs::path to = out / "img" / frames[i].filename ();
    if ((int) i < hidden.first || (int) i >= hidden.first + hidden.length) {
      fs::copy_file (frames[i], to);
      continue;
    }
    cv::Mat im = otb::read_frame (frames[i]);
    texture.copyTo (im (r));
    if (!cv::imwrite (to.string (), im, { cv::IMWRITE_JPEG_QUALITY, 95 }))
      throw error (to, "cannot be written");
  }
  write_truth (out / "groundtruth_rect.txt", truth, hidden);
  otb::copy_attributes (src, out);
  std::printf ("%s: frames %d-%d hidden under %dx%d+%d+%d\n", out.c_str (), hidden.first + 1,
      hidden.first + hidden.length, r.width, r.height, r.x, r.y);
  return true;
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
  return otb::copy_sequences ("mcvt-occlude-sequence", argv[1], argv[2], occlude_sequence);
}
