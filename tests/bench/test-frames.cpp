// Unit test of tools/bench/frames.c, the libjpeg decoder of mcvt-bench,
// against cv::imread (IMREAD_COLOR), which the benchmark used before and
// which OpenCV's trackers were scored on:
//  - the same bytes, on a sample of every sequence in $MCVT_SHARED_DIR/data
//    (every 10th frame and the last) and on a grey JPEG;
//  - one buffer for a sequence: same-sized frames reuse it, a smaller frame
//    too;
//  - a clean error naming the file, and no pixels, for a missing, empty,
//    non-JPEG, PNG, truncated or corrupt file; the decoder works after it;
//  - a harmless warning (bytes between markers) decodes, noted;
//  - --idct: each decoding's default is its decoder's (slow for BGR, fast
//    for I420); the other integer method and the float one give pixels
//    at most a few grey levels off; the I420 planes with any of the three
//    equal GStreamer jpegdec's with that idct-method, byte for byte.
#include "frames.h"

extern "C" {
#include "test-common.h"
}

#include <glib/gstdio.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

std::string tmp_dir;

std::vector<unsigned char>
read_file (const std::string &path)
{
  std::ifstream in (path, std::ios::binary);
  return std::vector<unsigned char> (std::istreambuf_iterator<char> (in), {});
}

std::string
write_file (const std::string &name, const std::vector<unsigned char> &bytes)
{
  std::string path = tmp_dir + "/" + name;
  std::ofstream (path, std::ios::binary).write ((const char *) bytes.data (), bytes.size ());
  return path;
}

// Whether @frame holds exactly cv::imread's pixels of @path; prints where
// they differ otherwise.
bool
same_as_imread (const BenchFrame *frame, const std::string &path)
{
  cv::Mat ref = cv::imread (path, cv::IMREAD_COLOR);
  if (ref.empty () || ref.cols != frame->width || ref.rows != frame->height) {
    fprintf (stderr, "%s: imread gives %dx%d, frames.c %dx%d\n", path.c_str (),
        ref.cols, ref.rows, frame->width, frame->height);
    return false;
  }
  cv::Mat ours (frame->height, frame->width, CV_8UC3, (void *) frame->data, frame->stride);
  cv::Mat diff;
  cv::absdiff (ours, ref, diff);
  double max_diff;
  cv::minMaxLoc (diff.reshape (1), nullptr, &max_diff);
  if (max_diff != 0)
    fprintf (stderr, "%s: %d bytes differ from imread's, by up to %g\n", path.c_str (),
        cv::countNonZero (diff.reshape (1)), max_diff);
  return max_diff == 0;
}

// The frames of every sequence folder (one with img/) below @dir.
void
find_sequences (const std::string &dir, std::vector<std::vector<std::string>> &out)
{
  std::string img = dir + "/img";
  if (g_file_test (img.c_str (), G_FILE_TEST_IS_DIR)) {
    std::vector<std::string> frames;
    GDir *d = g_dir_open (img.c_str (), 0, nullptr);
    for (const char *name; d && (name = g_dir_read_name (d));)
      if (g_str_has_suffix (name, ".jpg"))
        frames.push_back (img + "/" + name);
    if (d)
      g_dir_close (d);
    std::sort (frames.begin (), frames.end ());
    if (!frames.empty ())
      out.push_back (frames);
    return;
  }
  GDir *d = g_dir_open (dir.c_str (), 0, nullptr);
  for (const char *name; d && (name = g_dir_read_name (d));) {
    std::string sub = dir + "/" + name;
    if (name[0] != '.' && g_file_test (sub.c_str (), G_FILE_TEST_IS_DIR))
      find_sequences (sub, out);
  }
  if (d)
    g_dir_close (d);
}

void
test_same_pixels_as_imread ()
{
  std::vector<std::vector<std::string>> sequences;
  find_sequences (test_shared_path ("data"), sequences);
  CHECK (sequences.size () >= 10);

  int compared = 0, identical = 0;
  for (const auto &frames : sequences) {
    BenchFrame *frame = bench_frame_new ({ BENCH_PIXELS_BGR, BENCH_IDCT_DEFAULT });
    const uint8_t *first_buffer = nullptr;
    for (size_t i = 0; i < frames.size (); i++) {
      if (i % 10 != 0 && i + 1 != frames.size ())
        continue;
      GError *error = nullptr;
      bool ok = bench_frame_load (frame, frames[i].c_str (), &error);
      CHECK (ok);
      if (!ok) {
        fprintf (stderr, "%s\n", error->message);
        g_error_free (error);
        continue;
      }
      CHECK (frame->stride == 3 * frame->width);
      CHECK (frame->warning == nullptr);
      // All frames of a sequence have one size: one buffer for all.
      if (!first_buffer)
        first_buffer = frame->data;
      CHECK (frame->data == first_buffer);
      compared++;
      identical += same_as_imread (frame, frames[i]);
    }
    bench_frame_free (frame);
  }
  printf ("%d of %d frames from %zu sequences identical to cv::imread\n", identical, compared,
      sequences.size ());
  CHECK (compared > 100);
  CHECK (identical == compared);
}

// A grey JPEG is expanded to three equal channels, as imread does.
void
test_grey ()
{
  cv::Mat grey (48, 64, CV_8UC1);
  cv::randu (grey, 0, 255);
  cv::GaussianBlur (grey, grey, cv::Size (5, 5), 0);
  std::string path = tmp_dir + "/grey.jpg";
  CHECK (cv::imwrite (path, grey));

  BenchFrame *frame = bench_frame_new ({ BENCH_PIXELS_BGR, BENCH_IDCT_DEFAULT });
  CHECK (bench_frame_load (frame, path.c_str (), nullptr));
  CHECK (frame->width == 64 && frame->height == 48);
  CHECK (same_as_imread (frame, path));
  bench_frame_free (frame);
}

// A smaller frame fits in the buffer of a bigger one.
void
test_buffer_reuse (const std::string &big)
{
  cv::Mat small = cv::imread (big, cv::IMREAD_COLOR) (cv::Rect (0, 0, 320, 200)).clone ();
  std::string small_path = tmp_dir + "/small.jpg";
  CHECK (cv::imwrite (small_path, small));

  BenchFrame *frame = bench_frame_new ({ BENCH_PIXELS_BGR, BENCH_IDCT_DEFAULT });
  CHECK (bench_frame_load (frame, big.c_str (), nullptr));
  const uint8_t *buffer = frame->data;
  CHECK (bench_frame_load (frame, small_path.c_str (), nullptr));
  CHECK (frame->data == buffer && frame->width == 320 && frame->height == 200);
  CHECK (same_as_imread (frame, small_path));
  CHECK (bench_frame_load (frame, big.c_str (), nullptr));
  CHECK (frame->data == buffer);
  bench_frame_free (frame);
}

// Fails with a message naming @path and containing @what, leaves no pixels,
// and the same frame then decodes @good as imread does.
void
expect_error (BenchFrame *frame, const std::string &path, const char *what,
    const std::string &good)
{
  GError *error = nullptr;
  bool ok = bench_frame_load (frame, path.c_str (), &error);
  CHECK (!ok);
  CHECK (error != nullptr);
  if (error) {
    printf ("%s\n", error->message);
    CHECK (std::strstr (error->message, path.c_str ()) != nullptr);
    CHECK (std::strstr (error->message, what) != nullptr);
    g_error_free (error);
  }
  CHECK (frame->data == nullptr && frame->width == 0);

  CHECK (bench_frame_load (frame, good.c_str (), nullptr));
  CHECK (same_as_imread (frame, good));
}

void
test_errors (const std::string &good)
{
  std::vector<unsigned char> jpeg = read_file (good);
  CHECK (jpeg.size () > 10000);
  BenchFrame *frame = bench_frame_new ({ BENCH_PIXELS_BGR, BENCH_IDCT_DEFAULT });

  expect_error (frame, tmp_dir + "/missing.jpg", "cannot open", good);
  expect_error (frame, write_file ("empty.jpg", {}), "empty file", good);
  std::string text = "this is not a JPEG\n";
  expect_error (frame, write_file ("text.jpg", std::vector<unsigned char> (text.begin (), text.end ())),
      "only JPEG frames are supported", good);

  std::vector<unsigned char> png;
  cv::imencode (".png", cv::Mat (8, 8, CV_8UC3, cv::Scalar (1, 2, 3)), png);
  expect_error (frame, write_file ("png.jpg", png), "a PNG image; only JPEG frames are supported", good);

  // Cut in the middle of the scan: libjpeg would pad it with grey.
  std::vector<unsigned char> cut (jpeg.begin (), jpeg.begin () + jpeg.size () / 2);
  expect_error (frame, write_file ("truncated.jpg", cut), "Premature end of JPEG file", good);

  // Only the markers before the frame header: a libjpeg error, not a warning.
  std::vector<unsigned char> header (jpeg.begin (), jpeg.begin () + 200);
  expect_error (frame, write_file ("header-only.jpg", header), "cannot decode this JPEG frame", good);

  // A marker in the middle of the entropy-coded data.
  std::vector<unsigned char> marker = jpeg;
  marker[marker.size () / 2] = 0xFF;
  marker[marker.size () / 2 + 1] = 0xD3;
  expect_error (frame, write_file ("marker.jpg", marker), "Corrupt JPEG data", good);

  bench_frame_free (frame);
}

// Bytes between the end of the scan and EOI: libjpeg warns, the image is
// whole, imread gives the same pixels.
void
test_harmless_warning (const std::string &good)
{
  std::vector<unsigned char> jpeg = read_file (good);
  CHECK (jpeg[jpeg.size () - 2] == 0xFF && jpeg[jpeg.size () - 1] == 0xD9);
  jpeg.insert (jpeg.end () - 2, { 0x00, 0x11, 0x22 });
  std::string path = write_file ("extraneous.jpg", jpeg);

  BenchFrame *frame = bench_frame_new ({ BENCH_PIXELS_BGR, BENCH_IDCT_DEFAULT });
  GError *error = nullptr;
  CHECK (bench_frame_load (frame, path.c_str (), &error));
  CHECK (error == nullptr);
  CHECK (frame->warning && std::strstr (frame->warning, "extraneous bytes"));
  if (frame->warning)
    printf ("warning kept: %s\n", frame->warning);
  CHECK (same_as_imread (frame, path));
  bench_frame_free (frame);
}

// The bytes @frame holds after decoding @path as @decoding: the BGR rows,
// or the three I420 planes one after the other.
std::vector<uint8_t>
decode (BenchDecoding decoding, const std::string &path)
{
  BenchFrame *frame = bench_frame_new (decoding);
  std::vector<uint8_t> out;
  CHECK (bench_frame_load (frame, path.c_str (), nullptr));
  int planes = decoding.pixels == BENCH_PIXELS_I420 ? 3 : 1;
  for (int p = 0; p < planes && frame->data; p++) {
    int sub = p == 0 ? 1 : 2;
    int row_bytes = decoding.pixels == BENCH_PIXELS_I420 ? frame->width / sub : 3 * frame->width;
    const uint8_t *base = decoding.pixels == BENCH_PIXELS_I420 ? frame->planes[p] : frame->data;
    int stride = decoding.pixels == BENCH_PIXELS_I420 ? frame->strides[p] : frame->stride;
    for (int y = 0; y < frame->height / sub; y++)
      out.insert (out.end (), base + (size_t) y * stride, base + (size_t) y * stride + row_bytes);
  }
  bench_frame_free (frame);
  return out;
}

// How far apart two decodings of one frame are: the largest and the mean
// absolute difference of their bytes.
void
compare (const std::vector<uint8_t> &a, const std::vector<uint8_t> &b, int *max_diff, double *mean)
{
  CHECK (a.size () == b.size () && !a.empty ());
  long sum = 0;
  *max_diff = 0;
  for (size_t i = 0; i < a.size () && i < b.size (); i++) {
    int d = std::abs ((int) a[i] - (int) b[i]);
    sum += d;
    *max_diff = std::max (*max_diff, d);
  }
  *mean = a.empty () ? 0 : (double) sum / a.size ();
}

void
test_idct (const std::string &good)
{
  for (BenchPixels pixels : { BENCH_PIXELS_BGR, BENCH_PIXELS_I420 }) {
    BenchIdct own = pixels == BENCH_PIXELS_I420 ? BENCH_IDCT_FAST : BENCH_IDCT_SLOW;
    BenchIdct other = pixels == BENCH_PIXELS_I420 ? BENCH_IDCT_SLOW : BENCH_IDCT_FAST;
    std::vector<uint8_t> by_default = decode ({ pixels, BENCH_IDCT_DEFAULT }, good);
    CHECK (by_default == decode ({ pixels, own }, good));
    for (BenchIdct idct : { other, BENCH_IDCT_FLOAT }) {
      int max_diff;
      double mean;
      compare (by_default, decode ({ pixels, idct }, good), &max_diff, &mean);
      printf ("%s, the %s IDCT: bytes differ by up to %d, %.3f on average\n",
          pixels == BENCH_PIXELS_I420 ? "I420" : "BGR",
          idct == BENCH_IDCT_FLOAT ? "float" : "other integer", max_diff, mean);
      CHECK (max_diff > 0);           /* another decoding */
      CHECK (mean > 0.01 && mean < 2.0);  /* of the same picture */
    }
  }
}

// jpegdec's I420 planes of @path with @method (gst-launch-1.0, as a user's
// pipeline would decode it): one buffer of the three planes, which have no
// padding at the shared sequences' sizes (multiples of 8).
std::vector<uint8_t>
jpegdec_planes (const std::string &path, const char *method)
{
  std::string out = tmp_dir + "/jpegdec.yuv";
  std::string cmd = "gst-launch-1.0 -q filesrc location=\"" + path + "\" ! jpegdec idct-method="
      + method + " ! video/x-raw,format=I420 ! filesink location=\"" + out + "\"";
  int status = 0;
  CHECK (g_spawn_command_line_sync (cmd.c_str (), nullptr, nullptr, &status, nullptr));
  CHECK (status == 0);
  std::vector<unsigned char> bytes = read_file (out);
  g_unlink (out.c_str ());
  return std::vector<uint8_t> (bytes.begin (), bytes.end ());
}

void
test_idct_as_jpegdec ()
{
  const char *frames[] = { "data/UAV123_10fps/wakeboard7/img/000001.jpg",
    "data/UAVDT/S0601/img/img000001.jpg", "data/OTB100/MotorRolling/img/0001.jpg" };
  for (const char *f : frames) {
    std::string path = test_shared_path (f);
    CHECK (decode ({ BENCH_PIXELS_I420, BENCH_IDCT_SLOW }, path) == jpegdec_planes (path, "islow"));
    CHECK (decode ({ BENCH_PIXELS_I420, BENCH_IDCT_FAST }, path) == jpegdec_planes (path, "ifast"));
    CHECK (decode ({ BENCH_PIXELS_I420, BENCH_IDCT_FLOAT }, path) == jpegdec_planes (path, "float"));
  }
}

} // namespace

int
main ()
{
  char *dir = g_dir_make_tmp ("test-bench-frames-XXXXXX", nullptr);
  tmp_dir = dir;
  std::string good = test_shared_path ("data/UAV123_10fps/wakeboard7/img/000001.jpg");

  test_same_pixels_as_imread ();
  test_grey ();
  test_buffer_reuse (good);
  test_errors (good);
  test_harmless_warning (good);
  test_idct (good);
  test_idct_as_jpegdec ();

  GDir *d = g_dir_open (dir, 0, nullptr);
  for (const char *name; d && (name = g_dir_read_name (d));)
    g_remove ((tmp_dir + "/" + name).c_str ());
  if (d)
    g_dir_close (d);
  g_rmdir (dir);
  g_free (dir);
  return test_finish ();
}
