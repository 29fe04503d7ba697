// mcvt-scale-sequence: writes a copy of a real tracking sequence (OTB
// layout) at a smaller resolution, so that small targets can be measured on
// real footage: issue 11 asks for targets down to about 8 x 8 px, of which
// ../shared/data holds few (docs/protocol.md, "Small copies").
//
// Every frame is resized by the factor in both axes (OpenCV's INTER_AREA,
// which averages the pixels a smaller one covers, as a camera's lower
// resolution would) and written by OpenCV at JPEG quality 95; every truth
// box is multiplied by the factor, NaN lines kept. SRC is one sequence
// folder or a folder of them, one or two levels down; OUT mirrors it.
#include "otb-sequence.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr double kDefaultFactor = 0.4;  // docs/protocol.md's small copies
constexpr int kMinSide = 16;            // a smaller frame is refused

void write_truth (const fs::path &path, const std::vector<otb::Box> &boxes, double factor)
{
  std::ofstream out (path);
  char line[128];
  for (const otb::Box &b : boxes) {
    if (b.absent ())
      std::snprintf (line, sizeof line, "NaN,NaN,NaN,NaN");
    else
      std::snprintf (line, sizeof line, "%.3f,%.3f,%.3f,%.3f", b.x * factor, b.y * factor,
          b.w * factor, b.h * factor);
    out << line << '\n';
  }
  if (!out)
    throw otb::error (path, "cannot be written");
}

bool scale_sequence (const fs::path &src, const fs::path &out, double factor)
{
  std::vector<otb::Box> truth = otb::read_truth (src / "groundtruth_rect.txt");
  std::vector<fs::path> frames = otb::list_frames (src / "img");
  if (frames.empty ())
    throw otb::error (src / "img", "no frames (.jpg, .jpeg)");

  otb::make_frame_folder (out);
  cv::Size size;
  for (const fs::path &frame : frames) {
    cv::Mat im = otb::read_frame (frame), small;
    size = cv::Size ((int) std::lround (im.cols * factor), (int) std::lround (im.rows * factor));
    if (size.width < kMinSide || size.height < kMinSide)
      throw otb::error (frame, "would be " + std::to_string (size.width) + "x"
          + std::to_string (size.height) + " px, smaller than " + std::to_string (kMinSide));
    cv::resize (im, small, size, 0, 0, cv::INTER_AREA);
    fs::path to = out / "img" / frame.filename ();
    if (!cv::imwrite (to.string (), small, { cv::IMWRITE_JPEG_QUALITY, 95 }))
      throw otb::error (to, "cannot be written");
  }
  write_truth (out / "groundtruth_rect.txt", truth, factor);
  otb::copy_attributes (src, out);
  std::printf ("%s: %zu frames at %dx%d\n", out.c_str (), frames.size (), size.width, size.height);
  return true;
}

int usage (FILE *to)
{
  std::fprintf (to,
      "usage: mcvt-scale-sequence [--factor F] SRC OUT\n"
      "Copies the sequence (or every sequence one or two levels down) at SRC to OUT\n"
      "with its frames and truth boxes scaled by F (0 < F < 1, default %g).\n",
      kDefaultFactor);
  return to == stdout ? 0 : 2;
}

}  // namespace

int main (int argc, char **argv)
{
  std::vector<std::string> paths;
  double factor = kDefaultFactor;
  for (int i = 1; i < argc; i++) {
    std::string a = argv[i];
    if (a == "-h" || a == "--help")
      return usage (stdout);
    if (a == "--factor" && i + 1 < argc) {
      char *end;
      factor = std::strtod (argv[++i], &end);
      if (*end || !(factor > 0 && factor < 1)) {
        std::fprintf (stderr, "mcvt-scale-sequence: --factor wants a number between 0 and 1, got '%s'\n", argv[i]);
        return 2;
      }
    } else if (a.rfind ("-", 0) == 0) {
      std::fprintf (stderr, "mcvt-scale-sequence: unknown or incomplete option '%s'\n", a.c_str ());
      return usage (stderr);
    } else {
      paths.push_back (a);
    }
  }
  if (paths.size () != 2)
    return usage (stderr);
  return otb::copy_sequences ("mcvt-scale-sequence", paths[0], paths[1],
      [factor] (const fs::path &src, const fs::path &out) {
        return scale_sequence (src, out, factor);
      });
}
