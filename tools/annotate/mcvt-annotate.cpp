// mcvt-annotate: draws a tracker's boxes (and optionally the ground truth)
// onto the frames of an OTB-layout sequence, so a person can see the track.
//
//   mcvt-annotate [--groundtruth] [--every N] [--video FILE.avi] [--fps F]
//                 [--sheet FILE.png] SEQ_DIR RESULTS.txt OUT_DIR
//
// Frames are SEQ_DIR/img/* in the numeric order of the digits in their names;
// RESULTS.txt holds one x,y,w,h box per frame (commas or blanks between the
// numbers). Writes OUT_DIR/000001.jpg ... (every Nth frame with --every), an
// MJPEG AVI of all frames with --video, and with --sheet a contact sheet: eight
// frames spread over the sequence, each with a zoomed view of the target.
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Box {
  double x = 0, y = 0, w = 0, h = 0;
  // Trackers and datasets mark "no target" with NaN or a zero size.
  bool valid () const { return std::isfinite (x) && std::isfinite (y) && w > 0 && h > 0; }
};

// Colours (BGR). Result: magenta, which few scenes contain; ground truth:
// green; text: white on dark grey.
const cv::Scalar kResultColour (255, 40, 255);
const cv::Scalar kTruthColour (60, 220, 60);
const cv::Scalar kWhite (255, 255, 255);
const cv::Scalar kPanel (32, 32, 32);

// A frame's number for sorting: the digits of its name read as one integer
// ("img0012.jpg" -> 12). Names without digits sort after, by name.
long long frame_number (const fs::path &p)
{
  std::string digits;
  for (char c : p.stem ().string ())
    if (c >= '0' && c <= '9')
      digits += c;
  return digits.empty () ? -1 : std::strtoll (digits.c_str (), nullptr, 10);
}

bool is_image (const fs::path &p)
{
  std::string e = p.extension ().string ();
  std::transform (e.begin (), e.end (), e.begin (), ::tolower);
  return e == ".jpg" || e == ".jpeg" || e == ".png" || e == ".bmp";
}

// Reads every image file name under @dir, sorted by frame number.
bool list_frames (const fs::path &dir, std::vector<fs::path> *out, std::string *err)
{
  std::error_code ec;
  if (!fs::is_directory (dir, ec)) {
    *err = "no frame folder " + dir.string ();
    return false;
  }
  for (const auto &e : fs::directory_iterator (dir, ec))
    if (e.is_regular_file () && is_image (e.path ()))
      out->push_back (e.path ());
  if (ec) {
    *err = "cannot list " + dir.string () + ": " + ec.message ();
    return false;
  }
  if (out->empty ()) {
    *err = "no .jpg/.png/.bmp frames in " + dir.string ();
    return false;
  }
  std::sort (out->begin (), out->end (), [] (const fs::path &a, const fs::path &b) {
    long long na = frame_number (a), nb = frame_number (b);
    if ((na < 0) != (nb < 0))
      return nb < 0;
    return na != nb ? na < nb : a.filename () < b.filename ();
  });
  return true;
}

// Reads one box per non-empty line: four numbers separated by commas, tabs
// or spaces ("NaN" is accepted and marks a frame without a box).
bool read_boxes (const fs::path &path, std::vector<Box> *out, std::string *err)
{
  std::ifstream in (path);
  if (!in) {
    *err = "cannot open " + path.string () + ": " + std::strerror (errno);
    return false;
  }
  std::string line;
  for (int n = 1; std::getline (in, line); n++) {
    std::replace_if (line.begin (), line.end (), [] (char c) { return c == ',' || c == '\t' || c == '\r'; }, ' ');
    if (line.find_first_not_of (' ') == std::string::npos)
      continue;
    const char *s = line.c_str ();
    double v[4];
    char *end;
    for (int k = 0; k < 4; k++, s = end) {
      v[k] = std::strtod (s, &end);
      if (end == s) {
        *err = path.string () + ":" + std::to_string (n) + ": expected four numbers x,y,w,h, got '" + line + "'";
        return false;
      }
    }
    out->push_back (Box{v[0], v[1], v[2], v[3]});
  }
  return true;
}

cv::Rect to_rect (const Box &b, double scale, cv::Point2d origin = {0, 0})
{
  return cv::Rect ((int) std::lround ((b.x - origin.x) * scale), (int) std::lround ((b.y - origin.y) * scale),
      (int) std::lround (b.w * scale), (int) std::lround (b.h * scale));
}

// Text with a dark backing panel, top-left corner at @org.
void label (cv::Mat &img, const std::string &text, cv::Point org, double font_scale, const cv::Scalar &colour = kWhite)
{
  int thickness = std::max (1, (int) std::lround (font_scale * 1.6)), base = 0;
  cv::Size ts = cv::getTextSize (text, cv::FONT_HERSHEY_SIMPLEX, font_scale, thickness, &base);
  int pad = std::max (2, ts.height / 3);
  cv::Rect panel (org, cv::Size (ts.width + 2 * pad, ts.height + base + 2 * pad));
  cv::Mat roi = img (panel & cv::Rect (0, 0, img.cols, img.rows));
  roi = roi * 0.35 + kPanel * 0.65;
  cv::putText (img, text, org + cv::Point (pad, pad + ts.height), cv::FONT_HERSHEY_SIMPLEX,
      font_scale, colour, thickness, cv::LINE_AA);
}

// Draws the ground truth (thin) under the result (thick) on an image that is
// the frame scaled by @scale and shifted so that frame point @origin is (0,0).
void draw_boxes (cv::Mat &img, const Box &result, const Box *truth, double scale,
    int result_thickness, cv::Point2d origin = {0, 0})
{
  if (truth && truth->valid ())
    cv::rectangle (img, to_rect (*truth, scale, origin), kTruthColour, std::max (1, result_thickness / 3), cv::LINE_AA);
  if (result.valid ())
    cv::rectangle (img, to_rect (result, scale, origin), kResultColour, result_thickness, cv::LINE_AA);
}

// One full-size annotated frame: boxes and the frame number.
cv::Mat annotate_frame (const cv::Mat &frame, int number, const Box &result, const Box *truth)
{
  cv::Mat img = frame.clone ();
  int t = std::max (2, frame.rows / 240);
  draw_boxes (img, result, truth, 1.0, t);
  double fs = std::max (0.45, frame.rows / 900.0);
  label (img, "#" + std::to_string (number) + (result.valid () ? "" : "  no box"), cv::Point (t * 2, t * 2), fs);
  return img;
}

// One tile of the contact sheet: the frame scaled to @tile_w wide, boxes drawn
// at tile resolution (so lines stay crisp), the frame number, and with @zoom
// an enlarged view of the area around the result box in a corner.
cv::Mat sheet_tile (const cv::Mat &frame, int number, const Box &result, const Box *truth, int tile_w,
    bool zoom)
{
  double s = (double) tile_w / frame.cols;
  cv::Mat tile;
  cv::resize (frame, tile, cv::Size (tile_w, (int) std::lround (frame.rows * s)), 0, 0, cv::INTER_AREA);
  draw_boxes (tile, result, truth, s, 2);

  const Box &focus = result.valid () ? result : (truth && truth->valid () ? *truth : result);
  if (zoom && focus.valid ()) {
    // Zoom window: the box with a margin, at least 48 frame pixels, and at
    // least 1.5 times the tile's magnification (a large target is cropped).
    const int inset = tile.rows * 2 / 5;
    const double zs = std::max (inset / (std::max ({focus.w, focus.h, 48.0}) * 1.8), 1.5 * s);
    const double side = inset / zs;
    const cv::Point2d win (focus.x + focus.w / 2 - side / 2, focus.y + focus.h / 2 - side / 2);
    {
      cv::Mat M = (cv::Mat_<double> (2, 3) << zs, 0, -win.x * zs, 0, zs, -win.y * zs);
      cv::Mat view;
      cv::warpAffine (frame, view, M, cv::Size (inset, inset), cv::INTER_LINEAR, cv::BORDER_CONSTANT, kPanel);
      draw_boxes (view, result, truth, zs, 2, win);
      cv::rectangle (view, cv::Rect (0, 0, inset, inset), kWhite, 1);
      // Top-right unless that would hide the target; then another corner.
      const cv::Rect target = to_rect (focus, s) + cv::Size (8, 8) - cv::Point (4, 4);
      const int right = tile.cols - inset - 4, bottom = tile.rows - inset - 4;
      cv::Rect place;
      for (cv::Point corner : {cv::Point (right, 4), cv::Point (right, bottom), cv::Point (4, bottom), cv::Point (4, 4)}) {
        place = cv::Rect (corner, cv::Size (inset, inset));
        if ((place & target).empty ())
          break;
      }
      view.copyTo (tile (place));
    }
  }
  label (tile, "#" + std::to_string (number) + (result.valid () ? "" : "  no box"), cv::Point (4, 4), 0.5);
  return tile;
}

// The contact sheet: a title bar with the sequence name and a colour key,
// then @n tiles spread evenly over the sequence, four per row.
bool write_sheet (const fs::path &path, const std::string &title, const std::vector<fs::path> &frames,
    const std::vector<Box> &results, const std::vector<Box> *truth, std::string *err)
{
  const int n = std::min<int> (8, (int) frames.size ()), cols = std::min (4, n), rows = (n + cols - 1) / cols;
  const int tile_w = 400, gap = 6, head = 36;
  std::vector<int> pick;
  for (int k = 0; k < n; k++)
    pick.push_back (n == 1 ? 0 : (int) std::lround ((double) k * (frames.size () - 1) / (n - 1)));
  std::vector<cv::Mat> images;
  std::vector<double> sizes;  // the larger side of each picked box, in tile pixels
  for (int i : pick) {
    images.push_back (cv::imread (frames[i].string (), cv::IMREAD_COLOR));
    if (images.back ().empty ()) {
      *err = "cannot read frame " + frames[i].string ();
      return false;
    }
    if (results[i].valid ())
      sizes.push_back (std::max (results[i].w, results[i].h) * tile_w / images.back ().cols);
  }
  // Zoomed insets on every tile, or on none, so the sheet reads evenly: on
  // when the median target would be under ~50 pixels in a tile.
  std::sort (sizes.begin (), sizes.end ());
  const bool zoom = !sizes.empty () && sizes[sizes.size () / 2] < 50;
  std::vector<cv::Mat> tiles;
  for (int k = 0; k < n; k++)
    tiles.push_back (sheet_tile (images[k], pick[k] + 1, results[pick[k]],
        truth ? &(*truth)[pick[k]] : nullptr, tile_w, zoom));
  int tile_h = 0;
  for (const auto &t : tiles)
    tile_h = std::max (tile_h, t.rows);
  cv::Mat sheet (head + rows * (tile_h + gap) + gap, cols * (tile_w + gap) + gap, CV_8UC3, kPanel);
  for (int k = 0; k < n; k++)
    tiles[k].copyTo (sheet (cv::Rect (gap + (k % cols) * (tile_w + gap), head + (k / cols) * (tile_h + gap), tile_w, tiles[k].rows)));

  // Title on the left, key on the right.
  cv::putText (sheet, title, cv::Point (gap + 4, 25), cv::FONT_HERSHEY_SIMPLEX, 0.65, kWhite, 1, cv::LINE_AA);
  int x = sheet.cols - gap - 4;
  auto key = [&] (const std::string &text, const cv::Scalar &c, int thick) {
    int w = cv::getTextSize (text, cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, nullptr).width;
    x -= w;
    cv::putText (sheet, text, cv::Point (x, 24), cv::FONT_HERSHEY_SIMPLEX, 0.5, kWhite, 1, cv::LINE_AA);
    x -= 34;
    cv::rectangle (sheet, cv::Rect (x, 12, 26, 14), c, thick, cv::LINE_AA);
    x -= 18;
  };
  if (truth)
    key ("ground truth", kTruthColour, 1);
  key ("tracker", kResultColour, 2);

  if (!cv::imwrite (path.string (), sheet, {cv::IMWRITE_PNG_COMPRESSION, 9})) {
    *err = "cannot write " + path.string ();
    return false;
  }
  return true;
}

bool parse_positive (const char *s, double *out)
{
  char *end;
  double v = std::strtod (s, &end);
  if (end == s || *end || !(v > 0) || !std::isfinite (v))
    return false;
  *out = v;
  return true;
}

int usage (FILE *to)
{
  std::fprintf (to,
      "usage: mcvt-annotate [--groundtruth] [--every N] [--video FILE.avi] [--fps F]\n"
      "                     [--sheet FILE.png] SEQ_DIR RESULTS.txt OUT_DIR\n"
      "Draws the boxes of RESULTS.txt (x,y,w,h per frame; thick red) and with\n"
      "--groundtruth those of SEQ_DIR/groundtruth_rect.txt (thin green) onto the\n"
      "frames in SEQ_DIR/img and writes OUT_DIR/000001.jpg ...\n"
      "  --every N    write only frames 1, 1+N, 1+2N, ... as JPEG (default 1)\n"
      "  --video F    also write all annotated frames to the MJPEG AVI F\n"
      "  --fps F      frame rate of the video (default 10)\n"
      "  --sheet F    also write a contact sheet of 8 frames to the PNG F\n");
  return to == stdout ? 0 : 2;
}

int fail (const std::string &msg)
{
  std::fprintf (stderr, "mcvt-annotate: %s\n", msg.c_str ());
  return 1;
}

}  // namespace

int main (int argc, char **argv)
{
  bool use_truth = false;
  double every = 1, fps = 10;
  std::string video_path, sheet_path;
  std::vector<std::string> pos;

  for (int i = 1; i < argc; i++) {
    std::string a = argv[i];
    bool has_value = i + 1 < argc;
    if (a == "-h" || a == "--help")
      return usage (stdout);
    else if (a == "--groundtruth")
      use_truth = true;
    else if (a == "--every" && has_value) {
      if (!parse_positive (argv[++i], &every) || every != std::floor (every))
        return fail (std::string ("--every wants a whole number >= 1, got '") + argv[i] + "'");
    } else if (a == "--fps" && has_value) {
      if (!parse_positive (argv[++i], &fps))
        return fail (std::string ("--fps wants a positive number, got '") + argv[i] + "'");
    } else if (a == "--video" && has_value)
      video_path = argv[++i];
    else if (a == "--sheet" && has_value)
      sheet_path = argv[++i];
    else if (a.size () > 1 && a[0] == '-') {
      std::fprintf (stderr, "mcvt-annotate: unknown or incomplete option '%s'\n", a.c_str ());
      return usage (stderr);
    } else
      pos.push_back (a);
  }
  if (pos.size () != 3)
    return usage (stderr);
  const fs::path seq_dir (pos[0]), results_path (pos[1]), out_dir (pos[2]);

  std::string err;
  std::error_code ec;
  if (!fs::is_directory (seq_dir, ec))
    return fail ("no sequence folder " + seq_dir.string ());
  std::vector<fs::path> frames;
  if (!list_frames (seq_dir / "img", &frames, &err))
    return fail (err);
  const size_t n = frames.size ();

  std::vector<Box> results, truth;
  if (!read_boxes (results_path, &results, &err))
    return fail (err);
  if (results.size () < n)
    return fail (results_path.string () + " has " + std::to_string (results.size ()) + " boxes but "
        + (seq_dir / "img").string () + " has " + std::to_string (n) + " frames");
  if (results.size () > n)
    std::fprintf (stderr, "mcvt-annotate: warning: %s has %zu boxes for %zu frames; using the first %zu\n",
        results_path.c_str (), results.size (), n, n);
  if (use_truth) {
    const fs::path gt_path = seq_dir / "groundtruth_rect.txt";
    if (!read_boxes (gt_path, &truth, &err))
      return fail (err);
    if (truth.size () < n)
      return fail (gt_path.string () + " has " + std::to_string (truth.size ()) + " boxes but the sequence has "
          + std::to_string (n) + " frames");
  }

  fs::create_directories (out_dir, ec);
  if (ec)
    return fail ("cannot create " + out_dir.string () + ": " + ec.message ());

  cv::VideoWriter video;
  cv::Size video_size;
  const std::vector<int> jpeg = {cv::IMWRITE_JPEG_QUALITY, 90};
  const size_t step = (size_t) every;
  size_t written = 0;
  for (size_t i = 0; i < n; i++) {
    const bool want_jpeg = i % step == 0;
    if (!want_jpeg && video_path.empty ())
      continue;
    cv::Mat frame = cv::imread (frames[i].string (), cv::IMREAD_COLOR);
    if (frame.empty ())
      return fail ("cannot read frame " + frames[i].string ());
    cv::Mat img = annotate_frame (frame, (int) i + 1, results[i], use_truth ? &truth[i] : nullptr);
    if (want_jpeg) {
      char name[32];
      std::snprintf (name, sizeof name, "%06zu.jpg", i + 1);
      const fs::path path = out_dir / name;
      if (!cv::imwrite (path.string (), img, jpeg))
        return fail ("cannot write " + path.string ());
      written++;
    }
    if (!video_path.empty ()) {
      if (!video.isOpened ()) {
        video_size = img.size ();
        if (!video.open (video_path, cv::VideoWriter::fourcc ('M', 'J', 'P', 'G'), fps, video_size))
          return fail ("cannot open video " + video_path + " for writing");
      }
      // A video has one frame size: scale any odd-sized frame to the first.
      if (img.size () != video_size)
        cv::resize (img, img, video_size);
      video.write (img);
    }
  }
  video.release ();
  std::printf ("mcvt-annotate: %zu annotated frames in %s\n", written, out_dir.c_str ());
  if (!video_path.empty ())
    std::printf ("mcvt-annotate: video of %zu frames in %s\n", n, video_path.c_str ());

  if (!sheet_path.empty ()) {
    std::string title = seq_dir.filename ().string ();
    if (title.empty ())
      title = seq_dir.parent_path ().filename ().string ();
    // Name the results by their last two path parts: "<tracker>/<sequence>.txt".
    fs::path shown = results_path.filename ();
    if (results_path.has_parent_path () && !results_path.parent_path ().filename ().empty ())
      shown = results_path.parent_path ().filename () / shown;
    title += "   " + std::to_string (n) + " frames, boxes from " + shown.string ();
    if (!write_sheet (sheet_path, title, frames, results, use_truth ? &truth : nullptr, &err))
      return fail (err);
    std::printf ("mcvt-annotate: contact sheet in %s\n", sheet_path.c_str ());
  }
  return 0;
}
