// mcvt-synth-sequence: writes a small synthetic tracking sequence in the OTB
// layout (OUT_DIR/img/000001.jpg ..., OUT_DIR/groundtruth_rect.txt) so the
// tools and tests have something to run on when no real sequence is at hand.
//
// The scene is a drone's-eye view made up from scratch: a textured, earthy
// background and a small, brightly patterned vehicle-like target that moves
// along a smooth closed path and slowly grows and shrinks. Every pixel comes
// from a fixed-seed PRNG of our own and OpenCV's deterministic resize, so the
// same arguments always give the same frames.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace {

// SplitMix64: tiny, well mixed, and the same on every platform.
struct Rng {
  uint64_t state;
  explicit Rng (uint64_t seed) : state (seed) {}
  uint64_t next () {
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1).
  double uniform () { return (next () >> 11) * (1.0 / 9007199254740992.0); }
};

constexpr double kTwoPi = 6.283185307179586;

// One channel of value noise: random grids of growing resolution, each blown
// up to the frame size with bicubic interpolation and summed with halving
// weights. Result roughly in [0, 1].
cv::Mat value_noise (Rng &rng, cv::Size size, int base_cells, int octaves)
{
  cv::Mat sum = cv::Mat::zeros (size, CV_32F);
  double weight = 0.5, total = 0.0;
  int cells = base_cells;
  for (int o = 0; o < octaves; o++, cells *= 2, weight *= 0.5) {
    int gw = std::max (2, cells), gh = std::max (2, cells * size.height / size.width);
    cv::Mat grid (gh, gw, CV_32F);
    for (int y = 0; y < gh; y++)
      for (int x = 0; x < gw; x++)
        grid.at<float> (y, x) = (float) rng.uniform ();
    cv::Mat up;
    cv::resize (grid, up, size, 0, 0, cv::INTER_CUBIC);
    sum += up * weight;
    total += weight;
  }
  return sum / total;
}

// The background: fields of two earthy colours blended by low-frequency noise,
// fine grain on top, and a few straight "tracks" so there is structure that is
// not the target.
cv::Mat make_background (Rng &rng, cv::Size size)
{
  cv::Mat blend = value_noise (rng, size, 4, 3);
  cv::Mat grain = value_noise (rng, size, 48, 2);
  const cv::Vec3f field_a (70, 110, 95);   // BGR: olive green
  const cv::Vec3f field_b (95, 125, 150);  // BGR: dry earth
  cv::Mat bg (size, CV_8UC3);
  for (int y = 0; y < size.height; y++) {
    for (int x = 0; x < size.width; x++) {
      float t = std::clamp ((blend.at<float> (y, x) - 0.3f) * 2.5f, 0.0f, 1.0f);
      float g = 0.75f + 0.5f * grain.at<float> (y, x);
      cv::Vec3f c = (field_a * (1.0f - t) + field_b * t) * g;
      bg.at<cv::Vec3b> (y, x) = cv::Vec3b (cv::saturate_cast<uint8_t> (c[0]),
          cv::saturate_cast<uint8_t> (c[1]), cv::saturate_cast<uint8_t> (c[2]));
    }
  }
  int thickness = std::max (2, size.height / 60);
  for (int i = 0; i < 3; i++) {
    cv::Point a ((int) (rng.uniform () * size.width), 0);
    cv::Point b ((int) (rng.uniform () * size.width), size.height - 1);
    if (i == 2)
      a = cv::Point (0, (int) (rng.uniform () * size.height)),
      b = cv::Point (size.width - 1, (int) (rng.uniform () * size.height));
    cv::line (bg, a, b, cv::Scalar (150, 160, 165), thickness, cv::LINE_AA);
  }
  return bg;
}

// The target at its reference size: a red body with yellow diagonal stripes,
// a blue disc and a dark rim. Colours no part of the background has, and
// edges in every direction for the gradient features.
cv::Mat make_target (cv::Size size)
{
  cv::Mat t (size, CV_8UC3, cv::Scalar (40, 40, 210));
  int stripe = std::max (3, size.width / 8);
  for (int y = 0; y < size.height; y++)
    for (int x = 0; x < size.width; x++)
      if (((x + y) / stripe) % 3 == 0)
        t.at<cv::Vec3b> (y, x) = cv::Vec3b (40, 210, 240);
  int r = std::min (size.width, size.height) / 4;
  cv::circle (t, cv::Point (size.width / 2, size.height / 2), r,
      cv::Scalar (200, 90, 20), cv::FILLED, cv::LINE_AA);
  cv::rectangle (t, cv::Rect (cv::Point (0, 0), size), cv::Scalar (30, 20, 20),
      std::max (2, size.height / 12));
  return t;
}

// The target's box in frame i: the centre runs along a Lissajous curve inside
// the frame, the size breathes by +-15 %. Periods are in frames, so the speed
// does not depend on --frames.
cv::Rect target_box (int i, cv::Size frame, cv::Size base)
{
  double cx = frame.width * (0.5 + 0.32 * std::sin (kTwoPi * i / 160.0));
  double cy = frame.height * (0.5 + 0.28 * std::sin (kTwoPi * i / 110.0 + 0.7));
  double s = 1.0 + 0.15 * std::sin (kTwoPi * i / 200.0);
  int w = (int) std::lround (base.width * s), h = (int) std::lround (base.height * s);
  return cv::Rect ((int) std::lround (cx - w / 2.0), (int) std::lround (cy - h / 2.0), w, h);
}

bool parse_int (const char *s, long lo, long hi, int *out)
{
  char *end;
  errno = 0;
  long v = std::strtol (s, &end, 10);
  if (errno || end == s || *end || v < lo || v > hi)
    return false;
  *out = (int) v;
  return true;
}

int usage (FILE *to)
{
  std::fprintf (to,
      "usage: mcvt-synth-sequence [--frames N] [--size WxH] OUT_DIR\n"
      "Writes a deterministic synthetic sequence: OUT_DIR/img/000001.jpg ... and\n"
      "OUT_DIR/groundtruth_rect.txt (x,y,w,h per frame). Default 120 frames, 640x360.\n");
  return to == stdout ? 0 : 2;
}

}  // namespace

int main (int argc, char **argv)
{
  int frames = 120, width = 640, height = 360;
  const char *out_dir = nullptr;

  for (int i = 1; i < argc; i++) {
    std::string a = argv[i];
    if (a == "-h" || a == "--help")
      return usage (stdout);
    if (a == "--frames" && i + 1 < argc) {
      if (!parse_int (argv[++i], 1, 100000, &frames)) {
        std::fprintf (stderr, "mcvt-synth-sequence: --frames wants a number from 1 to 100000, got '%s'\n", argv[i]);
        return 2;
      }
    } else if (a == "--size" && i + 1 < argc) {
      std::string s = argv[++i];
      size_t x = s.find ('x');
      if (x == std::string::npos || !parse_int (s.substr (0, x).c_str (), 64, 8192, &width)
          || !parse_int (s.substr (x + 1).c_str (), 64, 8192, &height)) {
        std::fprintf (stderr, "mcvt-synth-sequence: --size wants WxH with each side 64..8192, got '%s'\n", s.c_str ());
        return 2;
      }
    } else if (a.size () > 1 && a[0] == '-') {
      std::fprintf (stderr, "mcvt-synth-sequence: unknown or incomplete option '%s'\n", a.c_str ());
      return usage (stderr);
    } else if (!out_dir) {
      out_dir = argv[i];
    } else {
      std::fprintf (stderr, "mcvt-synth-sequence: more than one OUT_DIR given\n");
      return usage (stderr);
    }
  }
  if (!out_dir)
    return usage (stderr);

  const fs::path dir (out_dir), img_dir = dir / "img";
  std::error_code ec;
  fs::create_directories (img_dir, ec);
  if (ec) {
    std::fprintf (stderr, "mcvt-synth-sequence: cannot create %s: %s\n",
        img_dir.c_str (), ec.message ().c_str ());
    return 1;
  }
  // Frames left over from an earlier, longer run would not match the new
  // ground truth: remove our own numbered JPEGs first.
  for (const auto &e : fs::directory_iterator (img_dir, ec))
    if (e.path ().extension () == ".jpg")
      fs::remove (e.path (), ec);

  const cv::Size frame (width, height);
  Rng rng (0x4d435654u);  // "MCVT"
  const cv::Mat background = make_background (rng, frame);
  // About 9 % of the frame width, with a 4:3 aspect: a vehicle seen from above.
  const cv::Size base (std::max (12, width * 9 / 100), std::max (9, width * 27 / 400));
  const cv::Mat target = make_target (base);

  // The ground truth is written under a temporary name and renamed when all
  // frames are out, so an interrupted run leaves no file that looks complete.
  const fs::path gt_path = dir / "groundtruth_rect.txt", gt_part = dir / "groundtruth_rect.txt.part";
  fs::remove (gt_path, ec);
  FILE *gt = std::fopen (gt_part.c_str (), "w");
  if (!gt) {
    std::fprintf (stderr, "mcvt-synth-sequence: cannot write %s: %s\n",
        gt_part.c_str (), std::strerror (errno));
    return 1;
  }

  const std::vector<int> jpeg = {cv::IMWRITE_JPEG_QUALITY, 92};
  cv::Mat img, scaled, noise (frame, CV_8UC3);
  for (int i = 0; i < frames; i++) {
    const cv::Rect box = target_box (i, frame, base);
    background.copyTo (img);
    cv::resize (target, scaled, box.size (), 0, 0, cv::INTER_AREA);
    // The box stays inside the frame by construction of the path, but clip
    // anyway so odd --size values cannot break the copy.
    const cv::Rect vis = box & cv::Rect (cv::Point (0, 0), frame);
    scaled (vis - box.tl ()).copyTo (img (vis));
    // Sensor noise, +-6 grey levels, from our PRNG so it is reproducible.
    for (int y = 0; y < height; y++) {
      uint8_t *p = noise.ptr<uint8_t> (y);
      for (int x = 0; x < width * 3; x++)
        p[x] = (uint8_t) (rng.next () % 13);
    }
    img += noise;
    img -= cv::Scalar (6, 6, 6);

    char name[32];
    std::snprintf (name, sizeof name, "%06d.jpg", i + 1);
    const fs::path path = img_dir / name;
    if (!cv::imwrite (path.string (), img, jpeg)) {
      std::fprintf (stderr, "mcvt-synth-sequence: cannot write %s\n", path.c_str ());
      std::fclose (gt);
      return 1;
    }
    std::fprintf (gt, "%d,%d,%d,%d\n", box.x, box.y, box.width, box.height);
  }
  bool ok = std::fclose (gt) == 0;
  if (ok)
    fs::rename (gt_part, gt_path, ec);
  if (!ok || ec) {
    std::fprintf (stderr, "mcvt-synth-sequence: cannot write %s\n", gt_path.c_str ());
    return 1;
  }
  std::printf ("mcvt-synth-sequence: %d frames of %dx%d in %s\n", frames, width, height, dir.c_str ());
  return 0;
}
