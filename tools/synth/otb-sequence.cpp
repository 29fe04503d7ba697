// See otb-sequence.hpp.
#include "otb-sequence.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace otb {

std::runtime_error error (const fs::path &path, const std::string &what)
{
  return std::runtime_error (path.string () + ": " + what);
}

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

cv::Mat read_frame (const fs::path &path)
{
  cv::Mat im = cv::imread (path.string (), cv::IMREAD_COLOR);
  if (im.empty ())
    throw error (path, "cannot be decoded");
  return im;
}

static bool is_sequence (const fs::path &p)
{
  return fs::is_directory (p / "img");
}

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

void make_frame_folder (const fs::path &out)
{
  fs::create_directories (out / "img");
  for (const fs::path &stale : list_frames (out / "img"))
    fs::remove (stale);
}

void copy_attributes (const fs::path &src, const fs::path &out)
{
  if (fs::exists (src / "attributes.txt"))
    fs::copy_file (src / "attributes.txt", out / "attributes.txt",
        fs::copy_options::overwrite_existing);
}

int copy_sequences (const char *tool, const fs::path &src, const fs::path &out,
    const CopyFn &copy)
{
  try {
    if (!fs::is_directory (src))
      throw error (src, "not a folder");
    if (fs::weakly_canonical (out) == fs::weakly_canonical (src))
      throw error (out, "is SRC itself");
    int written = 0, left_out = 0;
    for (const fs::path &seq : find_sequences (src))
      (copy (seq.empty () ? src : src / seq, seq.empty () ? out : out / seq)
          ? written : left_out)++;
    std::printf ("%d sequences written, %d left out\n", written, left_out);
    return written ? 0 : 1;
  } catch (const std::exception &e) {
    std::fprintf (stderr, "%s: %s\n", tool, e.what ());
    return 1;
  }
}

}  // namespace otb
