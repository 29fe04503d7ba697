/* The KLV of a frame's track (plugins/mcvtklvcodec.c): the bytes of the
 * ST 0601 / ST 0903 packet written out by hand, the round trip of a
 * GstMcvtMeta at full precision, the pixel numbers, and bad input (every
 * truncation, every flipped byte, random bytes) refused with a reason. */
#include "test-plugins-common.h"

#include <math.h>
#include <string.h>

#include "gstmcvtmeta.h"
#include "mcvtklvcodec.h"

/* A meta as mcvtbin attaches it. */
static void
fill_meta (GstMcvtMeta *m, gdouble x, gdouble y, gdouble w, gdouble h)
{
  gst_mcvt_meta_clear (m);
  m->track_id = 3;
  m->state = GST_MCVT_STATE_VERIFIED;
  m->confidence = 0.8765432101234;
  m->initialised = FALSE;
  m->gate_passed = FALSE;
  m->verified = TRUE;
  m->box = (GstMcvtBox) { x, y, w, h };
}

static GByteArray *
write_frame (const McvtKlvFrame *f)
{
  GByteArray *out = g_byte_array_new ();

  mcvt_klv_write (f, out);
  return out;
}

GST_START_TEST (test_checksum_and_pixel_numbers)
{
  const guint8 bytes[] = { 0x01, 0x02, 0x03 };

  /* 0x0100 + 0x0002 + 0x0300 */
  fail_unless_equals_int (mcvt_klv_checksum (bytes, 3), 0x0402);
  fail_unless_equals_int (mcvt_klv_checksum (bytes, 0), 0);
  fail_unless_equals_uint64 (mcvt_klv_pixel_number (0, 0, 1280), 1);
  fail_unless_equals_uint64 (mcvt_klv_pixel_number (1279, 0, 1280), 1280);
  fail_unless_equals_uint64 (mcvt_klv_pixel_number (0, 1, 1280), 1281);
  fail_unless_equals_uint64 (mcvt_klv_pixel_number (1279, 719, 1280), 1280 * 720);
}
GST_END_TEST;

/* A frame without a track, byte by byte as ST 0601 and ST 0903 lay it out. */
GST_START_TEST (test_bytes_without_track)
{
  McvtKlvFrame f;
  GByteArray *out;
  guint8 want[] = {
    0x06, 0x0e, 0x2b, 0x34, 0x02, 0x0b, 0x01, 0x01, 0x0e, 0x01, 0x03, 0x01, 0x01, 0x00, 0x00, 0x00,
    31,                                          /* the local set's length */
    2, 8, 0x00, 0x05, 0xf0, 0x00, 0x11, 0x22, 0x33, 0x44,  /* precision time stamp */
    65, 1, 17,                                   /* ST 0601 version */
    74, 12,                                      /* VMTI */
      4, 1, 5,                                   /* ST 0903 version */
      5, 1, 0,                                   /* targets detected */
      6, 1, 0,                                   /* targets reported */
      7, 1, 42,                                  /* frame number */
    1, 2, 0, 0,                                  /* checksum, filled below */
  };
  guint16 sum;

  mcvt_klv_frame_init (&f);
  f.timestamp_us = G_GUINT64_CONSTANT (0x0005f00011223344);
  f.frame_number = 42;
  out = write_frame (&f);
  /* no frame size: no tags 8 and 9 */
  fail_unless_equals_int (want[16], sizeof want - 17);
  sum = mcvt_klv_checksum (want, sizeof want - 2);
  want[sizeof want - 2] = sum >> 8;
  want[sizeof want - 1] = sum & 0xff;
  fail_unless_equals_int (out->len, sizeof want);
  for (guint i = 0; i < sizeof want; i++)
    fail_unless (out->data[i] == want[i], "byte %u is 0x%02x, not 0x%02x", i, out->data[i],
        want[i]);
  g_byte_array_unref (out);
}
GST_END_TEST;

/* The VTarget's corners in a 1280x720 frame, and the meta back at full
 * precision through the project's packet. */
GST_START_TEST (test_round_trip)
{
  GstBuffer *buf = gst_buffer_new ();
  GstMcvtMeta *m = gst_buffer_add_mcvt_meta (buf);
  McvtKlvFrame f, back;
  GByteArray *out;
  gchar *error = NULL;

  fill_meta (m, 541.123456789, 296.5, 188.25, 130.75);
  mcvt_klv_frame_init (&f);
  f.timestamp_us = G_GUINT64_CONSTANT (1765939093123456);
  f.frame_number = 123456789;
  f.width = 1280;
  f.height = 720;
  mcvt_klv_frame_set_meta (&f, m);
  out = write_frame (&f);
  fail_unless (mcvt_klv_read (out->data, out->len, &back, &error), "%s", error);
  fail_unless_equals_uint64 (back.timestamp_us, f.timestamp_us);
  fail_unless_equals_uint64 (back.frame_number, 123456789);
  fail_unless_equals_int (back.width, 1280);
  fail_unless_equals_int (back.height, 720);
  /* corners: pixel (541, 296) .. (541 + 188 - 1, 297 + 131 - 1): round(296.5) is 297 */
  fail_unless (back.has_target);
  fail_unless_equals_int (back.target_id, 3);
  fail_unless_equals_float (back.target_box.x, 541);
  fail_unless_equals_float (back.target_box.y, 297);
  fail_unless_equals_float (back.target_box.width, 729 - 541);
  fail_unless_equals_float (back.target_box.height, 427 - 297);
  fail_unless_equals_int (back.confidence_level, 88);
  fail_unless (back.has_track);
  fail_unless_equals_int (back.track_id, 3);
  fail_unless_equals_int (back.state, GST_MCVT_STATE_VERIFIED);
  fail_unless (back.confidence == m->confidence);
  fail_unless (memcmp (&back.box, &m->box, sizeof m->box) == 0);
  fail_unless_equals_int (back.flags, MCVT_KLV_FLAG_VERIFIED);
  g_byte_array_unref (out);
  gst_buffer_unref (buf);
}
GST_END_TEST;

/* A box partly outside is cut to the frame; one wholly outside has no
 * VTarget, and its track still goes (the held box of a lost target). */
GST_START_TEST (test_box_outside)
{
  GstBuffer *buf = gst_buffer_new ();
  GstMcvtMeta *m = gst_buffer_add_mcvt_meta (buf);
  McvtKlvFrame f, back;
  GByteArray *out;
  gchar *error = NULL;

  mcvt_klv_frame_init (&f);
  f.width = 320;
  f.height = 240;
  fill_meta (m, -10, 200, 50, 100);
  mcvt_klv_frame_set_meta (&f, m);
  out = write_frame (&f);
  fail_unless (mcvt_klv_read (out->data, out->len, &back, &error), "%s", error);
  fail_unless (back.has_target);
  fail_unless_equals_float (back.target_box.x, 0);
  fail_unless_equals_float (back.target_box.y, 200);
  fail_unless_equals_float (back.target_box.width, 40);
  fail_unless_equals_float (back.target_box.height, 40);
  g_byte_array_unref (out);

  fill_meta (m, 400, 10, 50, 50);
  mcvt_klv_frame_set_meta (&f, m);
  out = write_frame (&f);
  fail_unless (mcvt_klv_read (out->data, out->len, &back, &error), "%s", error);
  fail_if (back.has_target);
  fail_unless (back.has_track);
  fail_unless_equals_float (back.box.x, 400);
  g_byte_array_unref (out);
  gst_buffer_unref (buf);
}
GST_END_TEST;

/* A long-form BER length, an unknown packet before ST 0601 and an unknown
 * tag inside it are all read past. */
GST_START_TEST (test_long_length_and_unknown)
{
  McvtKlvFrame f, back;
  GByteArray *plain, *longer = g_byte_array_new ();
  const guint8 other[20] = { 0x06, 0x0e, 0x2b, 0x34, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01,
    0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x03, 0xaa, 0xbb, 0xcc };
  const guint8 unknown_tag[] = { 99, 2, 0x12, 0x34 };
  gchar *error = NULL;
  guint len;
  guint16 sum;

  mcvt_klv_frame_init (&f);
  f.timestamp_us = 77;
  f.frame_number = 5;
  plain = write_frame (&f);
  len = plain->data[16];
  g_byte_array_append (longer, other, sizeof other);
  g_byte_array_append (longer, plain->data, 16);
  /* 0x82: two length bytes follow */
  g_byte_array_append (longer, (const guint8[]) { 0x82, 0x00, len + sizeof unknown_tag }, 3);
  g_byte_array_append (longer, unknown_tag, sizeof unknown_tag);
  g_byte_array_append (longer, plain->data + 17, len - 2);
  sum = mcvt_klv_checksum (longer->data + sizeof other, longer->len - sizeof other);
  g_byte_array_append (longer, (const guint8[]) { sum >> 8, sum & 0xff }, 2);
  fail_unless (mcvt_klv_read (longer->data, longer->len, &back, &error), "%s", error);
  fail_unless_equals_uint64 (back.timestamp_us, 77);
  fail_unless_equals_uint64 (back.frame_number, 5);
  g_byte_array_unref (plain);
  g_byte_array_unref (longer);
}
GST_END_TEST;

/* Every truncation, every single flipped bit and random bytes: refused
 * with a reason or read, never past the buffer (the run under ASan and
 * valgrind would show it). */
GST_START_TEST (test_bad_input)
{
  GstBuffer *buf = gst_buffer_new ();
  GstMcvtMeta *m = gst_buffer_add_mcvt_meta (buf);
  McvtKlvFrame f, back;
  GByteArray *out;
  GRand *rand = g_rand_new_with_seed (14);
  guint8 junk[256];
  gchar *error = NULL;

  mcvt_klv_frame_init (&f);
  f.width = 1280;
  f.height = 720;
  fill_meta (m, 100, 100, 60, 40);
  mcvt_klv_frame_set_meta (&f, m);
  out = write_frame (&f);
  for (guint n = 0; n < out->len; n++) {
    guint8 *copy = g_memdup2 (out->data, n);
    /* cut right after the ST 0601 packet: a whole frame without a track */
    if (n == 17u + out->data[16]) {
      fail_unless (mcvt_klv_read (copy, n, &back, &error), "%s", error);
      fail_if (back.has_track);
      g_free (copy);
      continue;
    }
    fail_if (mcvt_klv_read (copy, n, &back, &error), "%u of %u bytes read", n, out->len);
    fail_unless (error && *error);
    g_clear_pointer (&error, g_free);
    g_free (copy);
  }
  for (guint i = 0; i < out->len * 8; i++) {
    guint8 *copy = g_memdup2 (out->data, out->len);
    copy[i / 8] ^= 1 << (i % 8);
    /* the checksums catch a flip in a value; one in a key makes the
     * packet unknown (skipped) or the ST 0601 packet missing */
    if (!mcvt_klv_read (copy, out->len, &back, &error)) {
      fail_unless (error && *error);
      g_clear_pointer (&error, g_free);
    } else {
      fail_unless (memcmp (copy, mcvt_klv_st0601_key, 16) == 0
          && memcmp (copy + 16 + 1 + copy[16], mcvt_klv_mcvt_key, 16) != 0,
          "bit %u flipped and read as a whole frame", i);
    }
    g_free (copy);
  }
  for (guint i = 0; i < 2000; i++) {
    guint n = g_rand_int_range (rand, 0, sizeof junk);
    for (guint k = 0; k < n; k++)
      junk[k] = g_rand_int (rand);
    if (i % 2)
      memcpy (junk, mcvt_klv_st0601_key, MIN (n, 16));
    if (!mcvt_klv_read (junk, n, &back, &error))
      g_clear_pointer (&error, g_free);
  }
  g_rand_free (rand);
  g_byte_array_unref (out);
  gst_buffer_unref (buf);
}
GST_END_TEST;

static Suite *
mcvtklvcodec_suite (void)
{
  Suite *s = suite_create ("mcvtklvcodec");
  TCase *tc = tcase_create ("general");

  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_checksum_and_pixel_numbers);
  tcase_add_test (tc, test_bytes_without_track);
  tcase_add_test (tc, test_round_trip);
  tcase_add_test (tc, test_box_outside);
  tcase_add_test (tc, test_long_length_and_unknown);
  tcase_add_test (tc, test_bad_input);
  return s;
}

GST_CHECK_MAIN (mcvtklvcodec);
