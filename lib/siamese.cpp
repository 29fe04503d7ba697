/* The Siamese verifier (spec steps 6 and 7) behind a C API: NanoTrack's
 * backbone and head run through OpenCV DNN; the crops come from
 * mcvt_sample_patch() so every pixel format is read in place. No C++
 * exception leaves this file: each extern "C" function catches them and
 * returns an McvtError. */
#include "siamese.h"
#include "network-layers.h"

extern "C" {
#include "error.h"
#include "image.h"
#include "patch.h"
}

#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/core/version.hpp>
#include <opencv2/dnn.hpp>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef MCVT_ASSETS_DIR
#define MCVT_ASSETS_DIR "assets"
#endif

namespace {

constexpr int TEMPLATE_SIDE = 127;  /* template crop, pixels */
constexpr int SEARCH_SIDE = 255;    /* search crop, pixels */
constexpr int STRIDE = 16;          /* search-crop pixels between score-map cells */
constexpr double REGION_SIDE = 1.6; /* correction region side / target diagonal */
constexpr double MIN_PREDICTED_SIDE = 1e-3; /* frame pixels: a prediction's smallest side */
constexpr size_t OPENCV_MESSAGE_MAX = 200;
/* NanoTrack's tracking step: OpenCV TrackerNano's values, not tuned here */
constexpr double TRACK_PENALTY_K = 0.055;        /* size and aspect change penalty */
constexpr double TRACK_WINDOW_INFLUENCE = 0.455; /* weight of the Hann window */
constexpr double TRACK_LR = 0.37;                /* how fast the size follows */

const char *const TEMPLATE_INPUT = "input1";
const char *const SEARCH_INPUT = "input2";

/* OpenCV's message on one line, without its file, line and function (also
 * those of a nested error) and shortened. */
std::string
short_message (const cv::Exception &e)
{
  static const std::regex location (R"(OpenCV\([^)]*\) \S+:\d+: error: \([^)]*\)( in function '[^']*')?)");
  std::string in = std::regex_replace (e.err.empty () ? e.msg : e.err, location, ""), out;
  bool line_start = true;
  for (char c : in) {
    if (c == '\n' || c == '\r')
      line_start = true;
    if (c == '\n' || c == '\r' || c == '\t')
      c = ' ';
    if (line_start && c == '>')  /* OpenCV's quote marks of nested messages */
      continue;
    if (c != ' ')
      line_start = false;
    if (c == ' ' && (out.empty () || out.back () == ' '))
      continue;
    out += c;
  }
  while (!out.empty () && out.back () == ' ')
    out.pop_back ();
  if (e.code == cv::Error::StsAssert)
    out = "assertion failed: " + out;
  if (out.size () > OPENCV_MESSAGE_MAX)
    out = out.substr (0, OPENCV_MESSAGE_MAX - 3) + "...";
  return out.empty () ? "no message" : out;
}

std::string
shape_string (const cv::Mat &m)
{
  std::string s = "[";
  for (int i = 0; i < m.dims; i++)
    s += (i ? "," : "") + std::to_string (m.size[i]);
  return s + "]";
}

/* [1, channels, n, n] with channels and n > 0. */
bool
is_square_map (const cv::Mat &m, int *channels, int *n)
{
  if (m.dims != 4 || m.size[0] != 1 || m.size[1] < 1 || m.size[2] < 1
      || m.size[2] != m.size[3] || m.type () != CV_32F)
    return false;
  *channels = m.size[1];
  *n = m.size[2];
  return true;
}

/* Silences OpenCV's log while files are parsed (its importer logs parse
 * errors that we return instead), then restores the previous level. */
class QuietOpenCV {
 public:
  QuietOpenCV () : old_ (cv::utils::logging::setLogLevel (cv::utils::logging::LOG_LEVEL_SILENT)) {}
  ~QuietOpenCV () { cv::utils::logging::setLogLevel (old_); }
  QuietOpenCV (const QuietOpenCV &) = delete;
  QuietOpenCV &operator= (const QuietOpenCV &) = delete;
 private:
  cv::utils::logging::LogLevel old_;
};

double
now_ms ()
{
  return std::chrono::duration<double, std::milli> (
      std::chrono::steady_clock::now ().time_since_epoch ()).count ();
}

/* SiamFC / NanoTrack context side of a w x h target. */
double
context_side (double w, double h)
{
  double p = 0.5 * (w + h);
  return std::sqrt ((w + p) * (h + p));
}

}  // namespace

struct _McvtSiamese {
  cv::dnn::Net backbone, head;
  std::string backbone_path, head_path;
  std::vector<cv::String> head_outputs_names;
  int score_output = 0, box_output = 1;  /* which head output is which */
  int map_size = 0;

  cv::Mat template_blob, search_blob;    /* 1 x 3 x side x side, RGB 0..255 */
  cv::Mat template_features;             /* backbone(template crop), a copy */
  std::vector<cv::Mat> head_outputs;
  std::vector<float> patch;              /* SEARCH_SIDE^2 interleaved RGB */
  std::vector<unsigned char> scratch;
  bool has_template = false;

  /* the last evaluation */
  std::vector<float> scores;             /* map_size^2 logits */
  std::vector<double> window;            /* map_size^2 Hann window of NanoTrack's step */
  bool has_map = false;
  double crop_cx = 0, crop_cy = 0;       /* frame position of the crop centre */
  double crop_step = 0;                  /* frame pixels per search-crop pixel */
  double region_half = 0;                /* half side of the correction region, frame px */
};

namespace {

/* Frame-pixel offset of cell (row, col) of the last score map from the crop
 * centre: cell (i, j) sits at search-crop pixel ((j - c) 16 + 127,
 * (i - c) 16 + 127), c = map_size / 2, and crop pixel 127 is the centre.
 * Returns whether the cell lies in the correction region. */
bool
cell_offset (const McvtSiamese *s, int row, int col, double *dx, double *dy)
{
  int c = s->map_size / 2;
  *dx = (double) (col - c) * STRIDE * s->crop_step;
  *dy = (double) (row - c) * STRIDE * s->crop_step;
  return std::fabs (*dx) <= s->region_half && std::fabs (*dy) <= s->region_half;
}

/* A box of finite coordinates, at least @min_side pixels each way. */
McvtStatus
check_box (const McvtBox *b, double min_side, McvtError *error)
{
  if (!b)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no box given");
  if (!std::isfinite (b->x) || !std::isfinite (b->y) || !std::isfinite (b->width)
      || !std::isfinite (b->height))
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "box has a non-finite coordinate");
  if (!(b->width >= min_side && b->height >= min_side))
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "box %gx%g is smaller than %g %s",
        b->width, b->height, min_side, min_side == 1 ? "pixel" : "pixels");
  return MCVT_OK;
}

/* Converts the exception being handled into an McvtError. Call only from a
 * catch block. */
McvtStatus
status_from_exception (McvtError *error, const char *what_failed)
{
  try {
    throw;
  } catch (const cv::Exception &e) {
    return mcvt_set_error (error, MCVT_ERROR_BAD_FILE, "%s: OpenCV: %s", what_failed,
        short_message (e).c_str ());
  } catch (const std::bad_alloc &) {
    return mcvt_set_error (error, MCVT_ERROR_NO_MEMORY, "%s: out of memory", what_failed);
  } catch (const std::exception &e) {
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "%s: %s", what_failed, e.what ());
  } catch (...) {
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "%s: unknown exception", what_failed);
  }
}

/* Samples the side x side crop of @crop_side frame pixels around (cx, cy)
 * into @blob (1 x 3 x side x side, planar RGB). */
void
sample_blob (McvtSiamese *s, const McvtImage *image, double cx, double cy,
    double crop_side, cv::Mat &blob)
{
  int side = blob.size[2];
  size_t n = (size_t) side * side;
  float *rgb = s->patch.data ();
  float *r = blob.ptr<float> (), *g = r + n, *b = g + n;

  mcvt_sample_patch (image, cx, cy, crop_side, crop_side, side, side, rgb,
      s->scratch.data ());
  for (size_t i = 0; i < n; i++, rgb += 3) {
    r[i] = rgb[0];
    g[i] = rgb[1];
    b[i] = rgb[2];
  }
}

McvtStatus
open_net (const char *path, const char *role, cv::dnn::Net &net, McvtError *error)
{
  FILE *f = std::fopen (path, "rb");
  if (!f)
    return mcvt_set_error (error, MCVT_ERROR_IO, "cannot open Siamese %s %s: %s", role, path,
        std::strerror (errno));
  std::fclose (f);
  try {
    QuietOpenCV quiet;
    net = cv::dnn::readNetFromONNX (path);
  } catch (const cv::Exception &e) {
    return mcvt_set_error (error, MCVT_ERROR_BAD_FILE, "cannot load Siamese %s %s: OpenCV: %s",
        role, path, short_message (e).c_str ());
  }
  if (net.empty ())
    return mcvt_set_error (error, MCVT_ERROR_BAD_FILE, "Siamese %s %s holds no network", role, path);
  net.setPreferableBackend (cv::dnn::DNN_BACKEND_OPENCV);
  net.setPreferableTarget (cv::dnn::DNN_TARGET_CPU);
  return MCVT_OK;
}

/* One forward of the backbone on zeros of @side x @side: the feature map's
 * channels and size, or an error naming the file. */
McvtStatus
probe_backbone (McvtSiamese *s, cv::Mat &blob, cv::Mat &features, int *channels,
    int *n, McvtError *error)
{
  int side = blob.size[2];
  cv::Mat out;
  blob.setTo (0);
  try {
    QuietOpenCV quiet;
    s->backbone.setInput (blob);
    out = s->backbone.forward ();
  } catch (const cv::Exception &e) {
    return mcvt_set_error (error, MCVT_ERROR_BAD_FILE,
        "Siamese backbone %s does not run on a [1,3,%d,%d] crop: OpenCV: %s",
        s->backbone_path.c_str (), side, side, short_message (e).c_str ());
  }
  if (!is_square_map (out, channels, n))
    return mcvt_set_error (error, MCVT_ERROR_BAD_FILE,
        "Siamese backbone %s maps a [1,3,%d,%d] crop to %s, expected [1,C,n,n] float",
        s->backbone_path.c_str (), side, side, shape_string (out).c_str ());
  out.copyTo (features);
  return MCVT_OK;
}

/* Whether the head was made for this backbone's features. OpenCV DNN infers a
 * convolution's group count from the channels it is given (input channels /
 * the weights' channels), so a head whose first convolutions take 48-channel
 * features also runs on 96 channels, as two groups, giving meaningless scores
 * (NanoTrack v3's backbone with v2's head). NanoTrack heads have dense and
 * depthwise convolutions only: a convolution with weights over more than one
 * channel that sees a different number of channels is such an inferred group,
 * which only a backbone of another release gives. Shapes come from OpenCV's
 * shape inference on the features' shapes; @zf and @xf are those features. */
McvtStatus
check_pairing (McvtSiamese *s, const cv::Mat &zf, const cv::Mat &xf, McvtError *error)
{
  cv::Ptr<cv::dnn::Layer> inputs = s->head.getLayer (0);
  std::vector<cv::dnn::MatShape> shapes (2);
  shapes.at (inputs->outputNameToIndex (TEMPLATE_INPUT)).assign (zf.size.p, zf.size.p + zf.dims);
  shapes.at (inputs->outputNameToIndex (SEARCH_INPUT)).assign (xf.size.p, xf.size.p + xf.dims);

  std::vector<int> ids;
  std::vector<std::vector<cv::dnn::MatShape>> in, out;
  s->head.getLayersShapes (shapes, ids, in, out);
  for (size_t i = 0; i < ids.size (); i++) {
    cv::Ptr<cv::dnn::Layer> layer = s->head.getLayer (ids[i]);
    if (layer->type != "Convolution" || layer->blobs.empty () || in[i].empty ()
        || in[i][0].size () != 4 || layer->blobs[0].dims != 4)
      continue;
    int takes = layer->blobs[0].size[1], given = in[i][0][1];
    if (takes > 1 && takes != given)
      return mcvt_set_error (error, MCVT_ERROR_BAD_FILE,
          "Siamese backbone %s and head %s are not a pair: the backbone gives %d-channel "
          "features (%s), the head's convolution %s takes %d channels; use the backbone and "
          "head of one NanoTrack release", s->backbone_path.c_str (), s->head_path.c_str (),
          zf.size[1], shape_string (zf).c_str (), layer->name.c_str (), takes);
  }
  return MCVT_OK;
}

McvtStatus
check_networks (McvtSiamese *s, McvtError *error)
{
  cv::Mat zf, xf;
  int cz, nz, cx, nx;
  McvtStatus status;

  if ((status = probe_backbone (s, s->template_blob, zf, &cz, &nz, error)) != MCVT_OK
      || (status = probe_backbone (s, s->search_blob, xf, &cx, &nx, error)) != MCVT_OK)
    return status;
  if (cz != cx || nx <= nz)
    return mcvt_set_error (error, MCVT_ERROR_BAD_FILE,
        "Siamese backbone %s gives %s on a 127 crop and %s on a 255 crop, expected "
        "[1,C,a,a] and [1,C,b,b] with b > a", s->backbone_path.c_str (),
        shape_string (zf).c_str (), shape_string (xf).c_str ());

  /* A network without the head's two inputs is no head at all (a backbone,
   * say): say so rather than blame the pairing below. */
  cv::Ptr<cv::dnn::Layer> inputs = s->head.getLayer (0);
  if (inputs->outputNameToIndex (TEMPLATE_INPUT) < 0 || inputs->outputNameToIndex (SEARCH_INPUT) < 0)
    return mcvt_set_error (error, MCVT_ERROR_BAD_FILE,
        "Siamese head %s has no inputs %s and %s: not a NanoTrack head", s->head_path.c_str (),
        TEMPLATE_INPUT, SEARCH_INPUT);
  try {
    QuietOpenCV quiet;
    s->head_outputs_names = s->head.getUnconnectedOutLayersNames ();
    s->head.setInput (zf, TEMPLATE_INPUT);
    s->head.setInput (xf, SEARCH_INPUT);
    s->head.forward (s->head_outputs, s->head_outputs_names);
  } catch (const cv::Exception &e) {
    return mcvt_set_error (error, MCVT_ERROR_BAD_FILE,
        "Siamese backbone %s and head %s are not a pair: the head does not run on the "
        "backbone's features (%s %s, %s %s): OpenCV: %s", s->backbone_path.c_str (),
        s->head_path.c_str (), TEMPLATE_INPUT, shape_string (zf).c_str (), SEARCH_INPUT,
        shape_string (xf).c_str (), short_message (e).c_str ());
  }

  std::string found;
  for (const cv::Mat &m : s->head_outputs)
    found += (found.empty () ? "" : " and ") + shape_string (m);
  int c0 = 0, n0 = 0, c1 = 0, n1 = 0;
  if (s->head_outputs.size () == 2 && is_square_map (s->head_outputs[0], &c0, &n0)
      && is_square_map (s->head_outputs[1], &c1, &n1) && n0 == n1
      && ((c0 == 2 && c1 == 4) || (c0 == 4 && c1 == 2))) {
    s->score_output = c0 == 2 ? 0 : 1;
    s->box_output = 1 - s->score_output;
    s->map_size = n0;
    return check_pairing (s, zf, xf, error);
  }
  return mcvt_set_error (error, MCVT_ERROR_BAD_FILE,
      "Siamese head %s gives %s, expected [1,2,n,n] scores and [1,4,n,n] boxes",
      s->head_path.c_str (), found.empty () ? "no output" : found.c_str ());
}

McvtSiamese *
siamese_new (const char *backbone_path, const char *head_path, int threads, McvtError *error)
{
  if (threads < 0) {
    mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "negative thread count %d", threads);
    return nullptr;
  }
  if (!backbone_path)
    backbone_path = mcvt_default_model_path (mcvt_siamese_default_backbone ());
  if (!head_path)
    head_path = mcvt_default_model_path (mcvt_siamese_default_head ());

  std::unique_ptr<McvtSiamese> owner (new McvtSiamese);
  McvtSiamese *s = owner.get ();
  s->backbone_path = backbone_path;
  s->head_path = head_path;
  if (threads > 0)
    cv::setNumThreads (threads);
  /* the layers are built on the first forward, in check_networks() */
  McvtNetworkLayersScope own_layers;
  if (open_net (backbone_path, "backbone", s->backbone, error) != MCVT_OK
      || open_net (head_path, "head", s->head, error) != MCVT_OK)
    return nullptr;

  int tz[4] = { 1, 3, TEMPLATE_SIDE, TEMPLATE_SIDE };
  int tx[4] = { 1, 3, SEARCH_SIDE, SEARCH_SIDE };
  s->template_blob.create (4, tz, CV_32F);
  s->search_blob.create (4, tx, CV_32F);
  s->patch.resize ((size_t) SEARCH_SIDE * SEARCH_SIDE * 3);
  s->scratch.resize (mcvt_sample_patch_scratch_size (SEARCH_SIDE, SEARCH_SIDE));
  if (check_networks (s, error) != MCVT_OK)
    return nullptr;
  s->scores.resize ((size_t) s->map_size * s->map_size);
  int n = s->map_size;
  for (int row = 0; row < n; row++)
    for (int col = 0; col < n; col++)
      s->window.push_back (0.25 * (1 - std::cos (2 * M_PI * row / (n - 1)))
          * (1 - std::cos (2 * M_PI * col / (n - 1))));
  return owner.release ();
}

/* NanoTrack's own tracking step on the last score map (SiamRPN++'s
 * post-processing, as OpenCV's TrackerNano does it): each cell's foreground
 * probability is damped by how much its regressed box changes the target's
 * size and aspect, then blended with a Hann window over the map, which
 * favours small motions; the best cell's regressed box is the target, its
 * size taken in by the damped probability times TRACK_LR, so that a doubtful
 * cell barely changes the size. Every cell of the map is a candidate, not only
 * those of the correction region. */
void
nanotrack_step (McvtSiamese *s, const McvtBox *p, const float *l, const float *t,
    const float *r, const float *b, McvtSiameseVerdict *out)
{
  int n = s->map_size, c = n / 2;
  double step = s->crop_step;
  double w = p->width / step, h = p->height / step;  /* the target in crop pixels */
  double size = context_side (w, h), ratio = w / h;
  double best = -1, best_penalty = 0, best_prob = 0;
  int best_cell = c * n + c;

  for (int i = 0; i < n * n; i++) {
    double bw = l[i] + r[i], bh = t[i] + b[i];
    if (!(bw > 0) || !(bh > 0))
      continue;
    double sc = context_side (bw, bh) / size, rc = ratio / (bw / bh);
    sc = std::max (sc, 1 / sc);
    rc = std::max (rc, 1 / rc);
    double penalty = std::exp (-(rc * sc - 1) * TRACK_PENALTY_K);
    double prob = 1 / (1 + std::exp (-(double) s->scores[i]));
    double pscore = penalty * prob * (1 - TRACK_WINDOW_INFLUENCE)
        + s->window[i] * TRACK_WINDOW_INFLUENCE;
    if (pscore > best) {
      best = pscore;
      best_cell = i;
      best_penalty = penalty;
      best_prob = prob;
    }
  }
  int i = best_cell, row = i / n, col = i % n;
  double cx = (col - c) * STRIDE + (r[i] - l[i]) / 2.0;
  double cy = (row - c) * STRIDE + (b[i] - t[i]) / 2.0;
  double lr = best_penalty * best_prob * TRACK_LR;
  double tw = (l[i] + r[i]) * step * lr + p->width * (1 - lr);
  double th = (t[i] + b[i]) * step * lr + p->height * (1 - lr);
  out->track_box.x = s->crop_cx + cx * step - tw / 2;
  out->track_box.y = s->crop_cy + cy * step - th / 2;
  out->track_box.width = tw;
  out->track_box.height = th;
  out->track_score = s->scores[i];
}

McvtStatus
siamese_evaluate (McvtSiamese *s, const McvtImage *image, const McvtBox *p,
    McvtSiameseVerdict *out)
{
  double cx = p->x + p->width / 2, cy = p->y + p->height / 2;
  double crop_side = context_side (p->width, p->height) * SEARCH_SIDE / TEMPLATE_SIDE;
  double t0, t1;

  sample_blob (s, image, cx, cy, crop_side, s->search_blob);
  t0 = now_ms ();
  s->backbone.setInput (s->search_blob);
  cv::Mat search_features = s->backbone.forward ();
  s->head.setInput (s->template_features, TEMPLATE_INPUT);
  s->head.setInput (search_features, SEARCH_INPUT);
  s->head.forward (s->head_outputs, s->head_outputs_names);
  t1 = now_ms ();

  const cv::Mat &cls = s->head_outputs[s->score_output];
  const cv::Mat &box = s->head_outputs[s->box_output];
  int n = s->map_size, c = n / 2;
  size_t cells = (size_t) n * n;
  if (cls.dims != 4 || cls.size[2] != n || box.dims != 4 || box.size[2] != n)
    throw std::runtime_error ("the head's output changed shape");
  const float *bg = cls.ptr<float> (), *fg = bg + cells;
  const float *l = box.ptr<float> (), *t = l + cells, *r = t + cells, *b = r + cells;

  s->crop_cx = cx;
  s->crop_cy = cy;
  s->crop_step = crop_side / SEARCH_SIDE;
  s->region_half = 0.5 * REGION_SIDE * std::hypot (p->width, p->height);
  s->has_map = true;

  /* the best candidate: the centre cell (always in the region) unless a cell
   * scores higher, the first in row order among equals */
  int best = c * n + c;
  double dx, dy;
  for (size_t i = 0; i < cells; i++)
    s->scores[i] = fg[i] - bg[i];
  for (int i = 0; i < (int) cells; i++)
    if (s->scores[i] > s->scores[best] && cell_offset (s, i / n, i % n, &dx, &dy))
      best = i;

  /* the cell plus its regressed centre ((r - l) / 2, (b - t) / 2), in
   * search-crop pixels */
  int row = best / n, col = best % n;
  cell_offset (s, row, col, &dx, &dy);
  double best_cx = cx + dx + (r[best] - l[best]) / 2.0 * s->crop_step;
  double best_cy = cy + dy + (b[best] - t[best]) / 2.0 * s->crop_step;

  std::memset (out, 0, sizeof *out);
  nanotrack_step (s, p, l, t, r, b, out);
  out->score = s->scores[(size_t) c * n + c];
  out->best_score = s->scores[best];
  out->best_box.x = best_cx - p->width / 2;
  out->best_box.y = best_cy - p->height / 2;
  out->best_box.width = p->width;
  out->best_box.height = p->height;
  out->best_row = row;
  out->best_col = col;
  out->map_size = n;
  out->cell = STRIDE * s->crop_step;
  out->ms = t1 - t0;
  return MCVT_OK;
}

}  // namespace

extern "C" {

const char *
mcvt_siamese_default_backbone (void)
{
  return "nanotrackv2/nanotrack_backbone_sim.onnx";
}

const char *
mcvt_siamese_default_head (void)
{
#if CV_VERSION_MAJOR > 4 || (CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR >= 7)
  return "nanotrackv2/nanotrack_head_sim.onnx";
#else
  return "nanotrackv2/nanotrack_head_sim_ocv46.onnx";
#endif
}

const char *
mcvt_default_model_path (const char *file)
{
  static thread_local char paths[4][4096];
  static thread_local int next = 0;
  const char *assets = std::getenv ("MCVT_ASSETS_DIR");
  char *path = paths[next];

  next = (next + 1) % 4;
  std::snprintf (path, sizeof paths[0], "%s/models/%s",
      assets && *assets ? assets : MCVT_ASSETS_DIR, file ? file : "");
  return path;
}

McvtSiamese *
mcvt_siamese_new (const char *backbone_path, const char *head_path, int threads,
    McvtError *error)
{
  try {
    return siamese_new (backbone_path, head_path, threads, error);
  } catch (...) {
    status_from_exception (error, "cannot create the Siamese network");
    return nullptr;
  }
}

void
mcvt_siamese_free (McvtSiamese *s)
{
  delete s;
}

McvtStatus
mcvt_siamese_set_template (McvtSiamese *s, const McvtImage *image,
    const McvtBox *box, McvtError *error)
{
  McvtStatus status;

  if (!s)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no Siamese network given");
  if ((status = mcvt_image_check (image, error)) != MCVT_OK
      || (status = check_box (box, 1.0, error)) != MCVT_OK)
    return status;
  if (box->x + box->width <= 0 || box->y + box->height <= 0 || box->x >= image->width
      || box->y >= image->height)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "box (%g, %g, %g, %g) lies outside the %dx%d image", box->x, box->y,
        box->width, box->height, image->width, image->height);
  try {
    s->has_template = false;
    sample_blob (s, image, box->x + box->width / 2, box->y + box->height / 2,
        context_side (box->width, box->height), s->template_blob);
    s->backbone.setInput (s->template_blob);
    s->backbone.forward ().copyTo (s->template_features);
    s->has_template = true;
    return MCVT_OK;
  } catch (...) {
    return status_from_exception (error, "cannot embed the Siamese template");
  }
}

McvtStatus
mcvt_siamese_evaluate (McvtSiamese *s, const McvtImage *image,
    const McvtBox *predicted, McvtSiameseVerdict *out, McvtError *error)
{
  McvtStatus status;

  if (!s || !out)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no Siamese network or verdict given");
  if (!s->has_template)
    return mcvt_set_error (error, MCVT_ERROR_NOT_INITIALISED,
        "mcvt_siamese_evaluate() before mcvt_siamese_set_template()");
  /* A prediction may be below a pixel: the box of a target of a few pixels
   * can shrink below one (the scale filter's lower limit keeps its search
   * patch at 5 pixels, not the box at one), and the search crop around it
   * is still defined; down to MIN_PREDICTED_SIDE, far below any target,
   * where the crop's size would underflow. */
  if ((status = mcvt_image_check (image, error)) != MCVT_OK
      || (status = check_box (predicted, MIN_PREDICTED_SIDE, error)) != MCVT_OK)
    return status;
  try {
    return siamese_evaluate (s, image, predicted, out);
  } catch (...) {
    s->has_map = false;
    return status_from_exception (error, "Siamese evaluation failed");
  }
}

const float *
mcvt_siamese_score_map (const McvtSiamese *s, int *size)
{
  if (size)
    *size = s && s->has_map ? s->map_size : 0;
  return s && s->has_map ? s->scores.data () : nullptr;
}

int
mcvt_siamese_cell_position (const McvtSiamese *s, int row, int col, double *x, double *y)
{
  if (!s || !s->has_map || row < 0 || col < 0 || row >= s->map_size || col >= s->map_size)
    return -1;
  double dx, dy;
  bool candidate = cell_offset (s, row, col, &dx, &dy);
  if (x)
    *x = s->crop_cx + dx;
  if (y)
    *y = s->crop_cy + dy;
  return candidate ? 1 : 0;
}

}  /* extern "C" */
