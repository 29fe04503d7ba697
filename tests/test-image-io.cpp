#include "test-image-io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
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
