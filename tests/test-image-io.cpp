#include "test-image-io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <string>
#include <vector>

extern "C" uint8_t *
test_load_rgb (const char *path, int *width, int *height)
{
  cv::Mat bgr = cv::imread (path, cv::IMREAD_COLOR), rgb;
  if (bgr.empty ())
    return nullptr;
  cv::cvtColor (bgr, rgb, cv::COLOR_BGR2RGB);
  size_t bytes = rgb.total () * 3;
  auto *out = static_cast<uint8_t *> (std::malloc (bytes));
  std::memcpy (out, rgb.data, bytes);
  *width = rgb.cols;
  *height = rgb.rows;
  return out;
}

extern "C" const char *
test_frame_path (const char *sequence, int index)
{
  static std::string path;
  std::vector<std::string> names;
  std::string dir = std::string (sequence) + "/img";
  if (DIR *d = opendir (dir.c_str ())) {
    while (dirent *e = readdir (d))
      if (e->d_name[0] != '.')
        names.push_back (e->d_name);
    closedir (d);
  }
  std::sort (names.begin (), names.end ());
  if (index < 1 || index > (int) names.size ())
    return "";
  path = dir + "/" + names[index - 1];
  return path.c_str ();
}

extern "C" int
test_groundtruth (const char *sequence, int index, double box[4])
{
  std::string path = std::string (sequence) + "/groundtruth_rect.txt";
  FILE *f = std::fopen (path.c_str (), "r");
  char line[256];
  int n = 0, ok = -1;
  while (f && std::fgets (line, sizeof line, f))
    if (++n == index) {
      for (char *c = line; *c; c++)
        if (*c == ',' || *c == '\t')
          *c = ' ';
      ok = std::sscanf (line, "%lf %lf %lf %lf", &box[0], &box[1], &box[2], &box[3]) == 4 ? 0 : -1;
      break;
    }
  if (f)
    std::fclose (f);
  return ok;
}

/* Full-range BT.601 of the RGB pixel @p, rounded. */
static uint8_t
luma (const uint8_t *p)
{
  return (uint8_t) std::lrint (0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]);
}

static uint8_t
chroma_u (const uint8_t *p)
{
  return (uint8_t) std::lrint (128 - 0.168736 * p[0] - 0.331264 * p[1] + 0.5 * p[2]);
}

static uint8_t
chroma_v (const uint8_t *p)
{
  return (uint8_t) std::lrint (128 + 0.5 * p[0] - 0.418688 * p[1] - 0.081312 * p[2]);
}

/* 4:2:2 packed, each pair's chroma that of its left pixel (as the 4:2:0
 * formats below take their block's top-left one). */
static uint8_t *
convert_422 (const uint8_t *rgb, int w, int h, McvtFormat format, McvtImage *image)
{
  int stride = 4 * ((w + 1) / 2);
  int uyvy = format == MCVT_FORMAT_UYVY;
  auto *out = static_cast<uint8_t *> (std::malloc ((size_t) stride * h));

  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++) {
      const uint8_t *p = rgb + 3 * ((size_t) y * w + x);
      uint8_t *pair = out + (size_t) y * stride + 4 * (x / 2);
      pair[2 * (x % 2) + uyvy] = luma (p);
      if (x % 2 == 0) {
        pair[uyvy ? 0 : 1] = chroma_u (p);
        pair[uyvy ? 2 : 3] = chroma_v (p);
        pair[2 + uyvy] = luma (p);  /* an odd width's last pair has no second pixel */
      }
    }
  mcvt_image_init_packed (image, format, w, h, out, stride);
  return out;
}

extern "C" uint8_t *
test_convert_rgb (const uint8_t *rgb, int w, int h, McvtFormat format, McvtImage *image)
{
  size_t n = (size_t) w * h;
  uint8_t *out;

  if (format == MCVT_FORMAT_YUY2 || format == MCVT_FORMAT_UYVY)
    return convert_422 (rgb, w, h, format, image);
  if (format == MCVT_FORMAT_GRAY8) {
    out = static_cast<uint8_t *> (std::malloc (n));
    for (size_t i = 0; i < n; i++)
      out[i] = luma (rgb + 3 * i);
    mcvt_image_init_packed (image, format, w, h, out, w);
    return out;
  }
  if (format == MCVT_FORMAT_I420 || format == MCVT_FORMAT_NV12) {
    out = static_cast<uint8_t *> (std::malloc (n * 3 / 2));
    for (size_t i = 0; i < n; i++)
      out[i] = luma (rgb + 3 * i);
    for (int y = 0; y < h / 2; y++)
      for (int x = 0; x < w / 2; x++) {
        const uint8_t *p = rgb + 3 * ((size_t) 2 * y * w + 2 * x);
        size_t c = (size_t) y * (w / 2) + x;
        if (format == MCVT_FORMAT_I420) {
          out[n + c] = chroma_u (p);
          out[n + n / 4 + c] = chroma_v (p);
        } else {
          out[n + 2 * c] = chroma_u (p);
          out[n + 2 * c + 1] = chroma_v (p);
        }
      }
    mcvt_image_init_planar (image, format, w, h, out);
    return out;
  }
  int bpp = format == MCVT_FORMAT_RGB || format == MCVT_FORMAT_BGR ? 3 : 4;
  int swap = format == MCVT_FORMAT_BGR || format == MCVT_FORMAT_BGRX;
  out = static_cast<uint8_t *> (std::malloc (n * bpp));
  for (size_t i = 0; i < n; i++) {
    const uint8_t *p = rgb + 3 * i;
    uint8_t *q = out + bpp * i;
    q[0] = swap ? p[2] : p[0];
    q[1] = p[1];
    q[2] = swap ? p[0] : p[2];
    if (bpp == 4)
      q[3] = 255;
  }
  mcvt_image_init_packed (image, format, w, h, out, w * bpp);
  return out;
}
