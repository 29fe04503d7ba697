/* KLV packets of a frame's track: MISB ST 0601 with ST 0903 VMTI in its
 * tag 74, and the project's local set (mcvtklvcodec.h). */
#include "mcvtklvcodec.h"

#include <math.h>
#include <string.h>

/* MISB ST 0601's UAS Datalink local set. */
const guint8 mcvt_klv_st0601_key[16] = {
  0x06, 0x0e, 0x2b, 0x34, 0x02, 0x0b, 0x01, 0x01,
  0x0e, 0x01, 0x03, 0x01, 0x01, 0x00, 0x00, 0x00,
};

/* The project's: a local set (02 0b: BER lengths, BER-OID tags) in the
 * experimental node (0f), then "MCVT" and the set's version, 1. Not
 * registered with SMPTE: a receiver that does not know it skips it. */
const guint8 mcvt_klv_mcvt_key[16] = {
  0x06, 0x0e, 0x2b, 0x34, 0x02, 0x0b, 0x01, 0x01,
  0x0f, 0x4d, 0x43, 0x56, 0x54, 0x01, 0x00, 0x00,
};

/* Tags. */
enum {
  ST0601_CHECKSUM = 1,
  ST0601_TIMESTAMP = 2,
  ST0601_VERSION = 65,
  ST0601_VMTI = 74,
};
enum {
  VMTI_VERSION = 4,
  VMTI_TOTAL_TARGETS = 5,
  VMTI_REPORTED_TARGETS = 6,
  VMTI_FRAME_NUMBER = 7,
  VMTI_FRAME_WIDTH = 8,
  VMTI_FRAME_HEIGHT = 9,
  VMTI_VTARGET_SERIES = 101,
};
enum {
  VTARGET_CENTROID = 1,
  VTARGET_TOP_LEFT = 2,
  VTARGET_BOTTOM_RIGHT = 3,
  VTARGET_CONFIDENCE = 5,
};
enum {
  MCVT_CHECKSUM = 1,
  MCVT_TRACK_ID = 2,
  MCVT_STATE = 3,
  MCVT_CONFIDENCE = 4,
  MCVT_BOX = 5,
  MCVT_FLAGS = 6,
};

/* ------------------------------------------------------------ writing */

/* BER length: one byte below 128, else 0x80 + the count of bytes that
 * follow, big-endian. */
static void
put_ber_length (GByteArray *out, gsize len)
{
  guint8 b[9];
  guint n = 0;

  if (len < 128) {
    b[0] = len;
    g_byte_array_append (out, b, 1);
    return;
  }
  for (gsize v = len; v; v >>= 8)
    n++;
  b[0] = 0x80 | n;
  for (guint i = 0; i < n; i++)
    b[1 + i] = len >> (8 * (n - 1 - i));
  g_byte_array_append (out, b, n + 1);
}

/* BER-OID: 7 bits a byte, most significant first, the high bit set on all
 * but the last (tags, the VTarget's id). */
static void
put_ber_oid (GByteArray *out, guint64 v)
{
  guint8 b[10];
  guint n = 0;

  do {
    b[9 - n] = (v & 0x7f) | (n ? 0x80 : 0);
    v >>= 7;
    n++;
  } while (v);
  g_byte_array_append (out, b + 10 - n, n);
}

static void
put_item (GByteArray *out, guint tag, const guint8 *value, gsize len)
{
  put_ber_oid (out, tag);
  put_ber_length (out, len);
  g_byte_array_append (out, value, len);
}

/* An unsigned integer in @n bytes, big-endian; @n 0: as few as hold it
 * (ST 0903's variable-length integers). */
static void
put_uint (GByteArray *out, guint tag, guint64 v, guint n)
{
  guint8 b[8];

  if (n == 0)
    for (n = 1; n < 8 && (v >> (8 * n)); n++);
  for (guint i = 0; i < n; i++)
    b[i] = v >> (8 * (n - 1 - i));
  put_item (out, tag, b, n);
}

static void
put_double_bytes (guint8 *b, gdouble v)
{
  guint64 bits;

  memcpy (&bits, &v, 8);
  for (guint i = 0; i < 8; i++)
    b[i] = bits >> (8 * (7 - i));
}

/* A whole packet: key, length, @value and the checksum item, which covers
 * everything before its own two bytes. */
static void
put_packet (GByteArray *out, const guint8 key[16], guint checksum_tag, const GByteArray *value)
{
  guint start = out->len;
  guint16 sum;
  guint8 b[2];

  g_byte_array_append (out, key, 16);
  put_ber_length (out, value->len + 4);
  g_byte_array_append (out, value->data, value->len);
  b[0] = checksum_tag;
  b[1] = 2;
  g_byte_array_append (out, b, 2);
  sum = mcvt_klv_checksum (out->data + start, out->len - start);
  b[0] = sum >> 8;
  b[1] = sum & 0xff;
  g_byte_array_append (out, b, 2);
}

guint64
mcvt_klv_pixel_number (guint col, guint row, guint width)
{
  return (guint64) row * width + col + 1;
}

guint16
mcvt_klv_checksum (const guint8 *data, gsize size)
{
  guint16 sum = 0;

  for (gsize i = 0; i < size; i++)
    sum += (i % 2 == 0) ? (guint16) (data[i] << 8) : data[i];
  return sum;
}

static guint
clamp_pixel (gdouble v, guint size)
{
  if (!(v > 0))
    return 0;
  return v >= size - 1 ? size - 1 : (guint) v;
}

/* The VTarget pack of @frame: its id, then centroid, corners, confidence. */
static void
put_vtarget (GByteArray *out, const McvtKlvFrame *frame)
{
  const GstMcvtBox *b = &frame->target_box;
  guint w = frame->width;
  guint x0 = b->x, y0 = b->y, x1 = b->x + b->width - 1, y1 = b->y + b->height - 1;

  put_ber_oid (out, frame->target_id);
  put_uint (out, VTARGET_CENTROID,
      mcvt_klv_pixel_number ((x0 + x1) / 2, (y0 + y1) / 2, w), 0);
  put_uint (out, VTARGET_TOP_LEFT, mcvt_klv_pixel_number (x0, y0, w), 0);
  put_uint (out, VTARGET_BOTTOM_RIGHT, mcvt_klv_pixel_number (x1, y1, w), 0);
  put_uint (out, VTARGET_CONFIDENCE, MIN (frame->confidence_level, 100), 1);
}

/* The VMTI local set as ST 0601's tag 74 carries it: without its own
 * checksum and time stamp, which are ST 0601's. */
static void
put_vmti (GByteArray *out, const McvtKlvFrame *frame)
{
  guint n = frame->has_target ? 1 : 0;

  put_uint (out, VMTI_VERSION, MCVT_KLV_ST0903_VERSION, 0);
  put_uint (out, VMTI_TOTAL_TARGETS, n, 0);
  put_uint (out, VMTI_REPORTED_TARGETS, n, 0);
  put_uint (out, VMTI_FRAME_NUMBER, frame->frame_number, 0);
  if (frame->width && frame->height) {
    put_uint (out, VMTI_FRAME_WIDTH, frame->width, 0);
    put_uint (out, VMTI_FRAME_HEIGHT, frame->height, 0);
  }
  if (n) {
    GByteArray *pack = g_byte_array_new (), *series = g_byte_array_new ();

    put_vtarget (pack, frame);
    put_ber_length (series, pack->len);
    g_byte_array_append (series, pack->data, pack->len);
    put_item (out, VMTI_VTARGET_SERIES, series->data, series->len);
    g_byte_array_unref (pack);
    g_byte_array_unref (series);
  }
}

static void
put_st0601 (GByteArray *out, const McvtKlvFrame *frame)
{
  GByteArray *ls = g_byte_array_new (), *vmti = g_byte_array_new ();

  /* The time stamp first: ST 0601 wants it there. */
  put_uint (ls, ST0601_TIMESTAMP, frame->timestamp_us, 8);
  put_uint (ls, ST0601_VERSION, MCVT_KLV_ST0601_VERSION, 1);
  put_vmti (vmti, frame);
  put_item (ls, ST0601_VMTI, vmti->data, vmti->len);
  put_packet (out, mcvt_klv_st0601_key, ST0601_CHECKSUM, ls);
  g_byte_array_unref (vmti);
  g_byte_array_unref (ls);
}

static void
put_mcvt (GByteArray *out, const McvtKlvFrame *frame)
{
  GByteArray *ls = g_byte_array_new ();
  guint8 b[32];

  put_uint (ls, MCVT_TRACK_ID, frame->track_id, 4);
  put_uint (ls, MCVT_STATE, frame->state, 1);
  put_double_bytes (b, frame->confidence);
  put_item (ls, MCVT_CONFIDENCE, b, 8);
  put_double_bytes (b, frame->box.x);
  put_double_bytes (b + 8, frame->box.y);
  put_double_bytes (b + 16, frame->box.width);
  put_double_bytes (b + 24, frame->box.height);
  put_item (ls, MCVT_BOX, b, 32);
  put_uint (ls, MCVT_FLAGS, frame->flags, 1);
  put_packet (out, mcvt_klv_mcvt_key, MCVT_CHECKSUM, ls);
  g_byte_array_unref (ls);
}

void
mcvt_klv_write (const McvtKlvFrame *frame, GByteArray *out)
{
  put_st0601 (out, frame);
  if (frame->has_track)
    put_mcvt (out, frame);
}

void
mcvt_klv_frame_init (McvtKlvFrame *frame)
{
  memset (frame, 0, sizeof *frame);
  frame->state = GST_MCVT_STATE_NOT_INITIALISED;
}

/* The whole pixels the box covers, cut to the frame: its top-left pixel is
 * the one its corner falls in after rounding, its bottom-right the one
 * before its rounded far corner. FALSE when none is in the frame. */
static gboolean
target_pixels (const GstMcvtBox *box, guint width, guint height, GstMcvtBox *pixels)
{
  gdouble x0 = round (box->x), y0 = round (box->y);
  gdouble x1 = round (box->x + box->width) - 1, y1 = round (box->y + box->height) - 1;
  guint c0, r0, c1, r1;

  if (!isfinite (x0) || !isfinite (y0) || !isfinite (x1) || !isfinite (y1)
      || x1 < 0 || y1 < 0 || x0 > width - 1 || y0 > height - 1 || x1 < x0 || y1 < y0)
    return FALSE;
  c0 = clamp_pixel (x0, width);
  r0 = clamp_pixel (y0, height);
  c1 = clamp_pixel (x1, width);
  r1 = clamp_pixel (y1, height);
  *pixels = (GstMcvtBox) { c0, r0, c1 - c0 + 1, r1 - r0 + 1 };
  return TRUE;
}

void
mcvt_klv_frame_set_meta (McvtKlvFrame *frame, const GstMcvtMeta *meta)
{
  gdouble c = isfinite (meta->confidence) ? CLAMP (meta->confidence, 0, 1) : 0;

  frame->has_track = TRUE;
  frame->track_id = meta->track_id;
  frame->state = meta->state;
  frame->confidence = meta->confidence;
  frame->box = meta->box;
  frame->flags = (meta->initialised ? MCVT_KLV_FLAG_INITIALISED : 0)
      | (meta->gate_passed ? MCVT_KLV_FLAG_GATE_PASSED : 0)
      | (meta->verified ? MCVT_KLV_FLAG_VERIFIED : 0)
      | (meta->corrected ? MCVT_KLV_FLAG_CORRECTED : 0);
  frame->has_target = frame->width && frame->height
      && target_pixels (&meta->box, frame->width, frame->height, &frame->target_box);
  frame->target_id = meta->track_id;
  frame->confidence_level = (guint) round (c * 100);
}

/* ------------------------------------------------------------ reading */

/* What is left to read. */
typedef struct {
  const guint8 *p;
  gsize left;
} Reader;

static gboolean
get_ber_length (Reader *r, gsize *len)
{
  guint n;

  if (r->left < 1)
    return FALSE;
  if (!(r->p[0] & 0x80)) {
    *len = r->p[0];
    r->p++, r->left--;
    return TRUE;
  }
  n = r->p[0] & 0x7f;
  /* 0x80 is BER's indefinite length, which KLV does not allow; more bytes
   * than a gsize holds (4 on a 32-bit board) would overflow it */
  if (n == 0 || n > sizeof (gsize) || r->left < 1 + n)
    return FALSE;
  *len = 0;
  for (guint i = 0; i < n; i++)
    *len = (*len << 8) | r->p[1 + i];
  r->p += 1 + n, r->left -= 1 + n;
  return TRUE;
}

static gboolean
get_ber_oid (Reader *r, guint64 *v)
{
  *v = 0;
  for (guint i = 0; i < 9; i++) {
    if (r->left < 1)
      return FALSE;
    *v = (*v << 7) | (r->p[0] & 0x7f);
    r->left--;
    if (!(*r->p++ & 0x80))
      return TRUE;
  }
  return FALSE;
}

/* The next item of a local set: its tag and value (@value->left bytes). */
static gboolean
get_item (Reader *r, guint64 *tag, Reader *value)
{
  gsize len;

  if (!get_ber_oid (r, tag) || !get_ber_length (r, &len) || len > r->left)
    return FALSE;
  value->p = r->p;
  value->left = len;
  r->p += len, r->left -= len;
  return TRUE;
}

static gboolean
value_uint (const Reader *v, guint64 *out)
{
  if (v->left < 1 || v->left > 8)
    return FALSE;
  *out = 0;
  for (gsize i = 0; i < v->left; i++)
    *out = (*out << 8) | v->p[i];
  return TRUE;
}

static gdouble
double_at (const guint8 *b)
{
  guint64 bits = 0;
  gdouble v;

  for (guint i = 0; i < 8; i++)
    bits = (bits << 8) | b[i];
  memcpy (&v, &bits, 8);
  return v;
}

#define FAIL(...) G_STMT_START { *error = g_strdup_printf (__VA_ARGS__); return FALSE; } G_STMT_END

/* What a VTarget pack gives before the frame size is known. */
typedef struct {
  gboolean seen;
  guint64 id, top_left, bottom_right, confidence;
  gboolean has_corners;
} VTarget;

static gboolean
read_vtarget (Reader pack, VTarget *t, gchar **error)
{
  guint64 tag, v;
  Reader value;
  gboolean tl = FALSE, br = FALSE;

  if (!get_ber_oid (&pack, &t->id))
    FAIL ("VTarget pack: truncated target id");
  while (pack.left) {
    if (!get_item (&pack, &tag, &value))
      FAIL ("VTarget pack: truncated item");
    if (tag != VTARGET_TOP_LEFT && tag != VTARGET_BOTTOM_RIGHT && tag != VTARGET_CONFIDENCE)
      continue;
    if (!value_uint (&value, &v))
      FAIL ("VTarget tag %" G_GUINT64_FORMAT ": %" G_GSIZE_FORMAT " bytes, not an integer",
          tag, value.left);
    if (tag == VTARGET_TOP_LEFT)
      t->top_left = v, tl = TRUE;
    else if (tag == VTARGET_BOTTOM_RIGHT)
      t->bottom_right = v, br = TRUE;
    else
      t->confidence = v;
  }
  t->has_corners = tl && br;
  t->seen = TRUE;
  return TRUE;
}

/* The first VTarget of a series; the others are skipped (one track). */
static gboolean
read_vtarget_series (Reader series, VTarget *t, gchar **error)
{
  while (series.left) {
    gsize len;
    Reader pack;

    if (!get_ber_length (&series, &len) || len > series.left)
      FAIL ("VTarget series: a pack's length runs past its end");
    pack = (Reader) { series.p, len };
    series.p += len, series.left -= len;
    if (!t->seen && !read_vtarget (pack, t, error))
      return FALSE;
  }
  return TRUE;
}

/* Pixel numbers back to a box, once the width is known. */
static gboolean
vtarget_box (const VTarget *t, McvtKlvFrame *frame, gchar **error)
{
  guint64 w = frame->width, h = frame->height, c0, r0, c1, r1;

  if (!t->has_corners || !w || !h)
    return TRUE;
  if (t->top_left < 1 || t->bottom_right < 1 || t->bottom_right > w * h)
    FAIL ("VTarget corners %" G_GUINT64_FORMAT ", %" G_GUINT64_FORMAT " outside a %"
        G_GUINT64_FORMAT "x%" G_GUINT64_FORMAT " frame", t->top_left, t->bottom_right, w, h);
  c0 = (t->top_left - 1) % w, r0 = (t->top_left - 1) / w;
  c1 = (t->bottom_right - 1) % w, r1 = (t->bottom_right - 1) / w;
  if (c1 < c0 || r1 < r0)
    FAIL ("VTarget bottom-right corner (%" G_GUINT64_FORMAT ",%" G_GUINT64_FORMAT
        ") above or left of its top-left (%" G_GUINT64_FORMAT ",%" G_GUINT64_FORMAT ")",
        c1, r1, c0, r0);
  frame->has_target = TRUE;
  frame->target_id = t->id;
  frame->target_box = (GstMcvtBox) { c0, r0, c1 - c0 + 1, r1 - r0 + 1 };
  frame->confidence_level = MIN (t->confidence, 100);
  return TRUE;
}

static gboolean
read_vmti (Reader vmti, McvtKlvFrame *frame, gchar **error)
{
  VTarget target = { 0 };
  guint64 tag, v;
  Reader value;

  while (vmti.left) {
    if (!get_item (&vmti, &tag, &value))
      FAIL ("VMTI local set: truncated item");
    if (tag == VMTI_VTARGET_SERIES) {
      if (!read_vtarget_series (value, &target, error))
        return FALSE;
      continue;
    }
    if (tag != VMTI_FRAME_NUMBER && tag != VMTI_FRAME_WIDTH && tag != VMTI_FRAME_HEIGHT)
      continue;
    if (!value_uint (&value, &v) || (tag != VMTI_FRAME_NUMBER && v > G_MAXINT))
      FAIL ("VMTI tag %" G_GUINT64_FORMAT ": not an integer of its range", tag);
    if (tag == VMTI_FRAME_NUMBER)
      frame->frame_number = v;
    else if (tag == VMTI_FRAME_WIDTH)
      frame->width = v;
    else
      frame->height = v;
  }
  /* the size may come after the targets */
  return vtarget_box (&target, frame, error);
}

/* The packet at @packet (@size bytes, its key included), whose last item
 * must be the checksum of tag @checksum_tag; the items before it into
 * @items. */
static gboolean
check_packet (const guint8 *packet, gsize size, const Reader *value, guint checksum_tag,
    const gchar *name, Reader *items, gchar **error)
{
  const guint8 *end = packet + size;
  guint16 sum;

  if (value->left < 4 || end[-4] != checksum_tag || end[-3] != 2)
    FAIL ("%s packet: no checksum (tag %u) at its end", name, checksum_tag);
  sum = (end[-2] << 8) | end[-1];
  if (sum != mcvt_klv_checksum (packet, size - 2))
    FAIL ("%s packet: checksum 0x%04x, computed 0x%04x", name, sum,
        mcvt_klv_checksum (packet, size - 2));
  *items = (Reader) { value->p, value->left - 4 };
  return TRUE;
}

static gboolean
read_st0601 (Reader items, McvtKlvFrame *frame, gchar **error)
{
  gboolean has_timestamp = FALSE;
  guint64 tag;
  Reader value;

  while (items.left) {
    if (!get_item (&items, &tag, &value))
      FAIL ("ST 0601 packet: truncated item");
    if (tag == ST0601_TIMESTAMP) {
      if (value.left != 8)
        FAIL ("ST 0601 time stamp: %" G_GSIZE_FORMAT " bytes, not 8", value.left);
      value_uint (&value, &frame->timestamp_us);
      has_timestamp = TRUE;
    } else if (tag == ST0601_VMTI && !read_vmti (value, frame, error)) {
      return FALSE;
    }
  }
  if (!has_timestamp)
    FAIL ("ST 0601 packet without its precision time stamp (tag 2)");
  return TRUE;
}

static gboolean
read_mcvt (Reader items, McvtKlvFrame *frame, gchar **error)
{
  gboolean has_id = FALSE, has_state = FALSE, has_box = FALSE;
  guint64 tag, v;
  Reader value;

  frame->confidence = NAN;
  while (items.left) {
    if (!get_item (&items, &tag, &value))
      FAIL ("MCVT packet: truncated item");
    if (tag == MCVT_CONFIDENCE && value.left == 8) {
      frame->confidence = double_at (value.p);
    } else if (tag == MCVT_BOX && value.left == 32) {
      frame->box = (GstMcvtBox) { double_at (value.p), double_at (value.p + 8),
        double_at (value.p + 16), double_at (value.p + 24) };
      has_box = TRUE;
    } else if (tag == MCVT_TRACK_ID && value_uint (&value, &v) && v <= G_MAXUINT) {
      frame->track_id = v;
      has_id = TRUE;
    } else if (tag == MCVT_STATE && value_uint (&value, &v)
        && v <= GST_MCVT_STATE_REACQUIRED) {
      frame->state = v;
      has_state = TRUE;
    } else if (tag == MCVT_FLAGS && value_uint (&value, &v)) {
      frame->flags = v;
    } else if (tag >= MCVT_TRACK_ID && tag <= MCVT_FLAGS) {
      FAIL ("MCVT packet: tag %" G_GUINT64_FORMAT " has a value out of its range", tag);
    }
  }
  if (!has_id || !has_state || !has_box)
    FAIL ("MCVT packet without its track id, state or box");
  frame->has_track = TRUE;
  return TRUE;
}

gboolean
mcvt_klv_read (const guint8 *data, gsize size, McvtKlvFrame *frame, gchar **error)
{
  Reader r = { data, size };
  gboolean has_st0601 = FALSE;

  mcvt_klv_frame_init (frame);
  while (r.left) {
    const guint8 *packet = r.p;
    Reader value, items;
    gsize len;

    if (r.left < 17)
      FAIL ("a packet of %" G_GSIZE_FORMAT " bytes: shorter than a key and a length", r.left);
    r.p += 16, r.left -= 16;
    if (!get_ber_length (&r, &len) || len > r.left)
      FAIL ("a packet's length runs past the end of the buffer");
    value = (Reader) { r.p, len };
    r.p += len, r.left -= len;
    if (memcmp (packet, mcvt_klv_st0601_key, 16) == 0) {
      if (!check_packet (packet, r.p - packet, &value, ST0601_CHECKSUM, "ST 0601", &items,
              error) || !read_st0601 (items, frame, error))
        return FALSE;
      has_st0601 = TRUE;
    } else if (memcmp (packet, mcvt_klv_mcvt_key, 16) == 0) {
      if (!check_packet (packet, r.p - packet, &value, MCVT_CHECKSUM, "MCVT", &items, error)
          || !read_mcvt (items, frame, error))
        return FALSE;
    }
  }
  if (!has_st0601)
    FAIL ("no ST 0601 packet");
  return TRUE;
}
