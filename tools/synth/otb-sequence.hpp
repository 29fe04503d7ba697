// A tracking sequence's folder in the OTB layout (img/ with the frames,
// groundtruth_rect.txt), as the tools that write copies of real sequences
// read it: mcvt-occlude-sequence and mcvt-scale-sequence.
#ifndef MCVT_OTB_SEQUENCE_HPP
#define MCVT_OTB_SEQUENCE_HPP

#include <opencv2/core.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace otb {

namespace fs = std::filesystem;

struct Box {
  double x, y, w, h;
  std::string line;  // as read, written back unchanged where the box is
  bool absent () const { return !(std::isfinite (x) && std::isfinite (y) && w > 0 && h > 0); }
};

// An error naming the file or folder it is about.
std::runtime_error error (const fs::path &path, const std::string &what);

// One x,y,w,h box per line, comma or white-space separated; NaN where the
// target is absent.
std::vector<Box> read_truth (const fs::path &path);

// The frames of img/ in the order mcvt-bench reads them: by number, then
// by name.
std::vector<fs::path> list_frames (const fs::path &img);

cv::Mat read_frame (const fs::path &path);

// Every sequence folder (one with img/) at SRC, one or two levels down,
// sorted, relative to SRC ("" when SRC is one).
std::vector<fs::path> find_sequences (const fs::path &src);

// OUT/img/ made, and emptied of the frames an earlier copy left there.
void make_frame_folder (const fs::path &out);

// SRC's attributes.txt, if it has one, copied over OUT's.
void copy_attributes (const fs::path &src, const fs::path &out);

// Writes the copy of one sequence (SRC sequence, OUT sequence); false when
// it leaves the sequence out (and said why).
using CopyFn = std::function<bool (const fs::path &, const fs::path &)>;

// Runs @copy on every sequence at SRC, into the same place under OUT;
// prints the count and returns main()'s exit status.
int copy_sequences (const char *tool, const fs::path &src, const fs::path &out,
    const CopyFn &copy);

}  // namespace otb

#endif
