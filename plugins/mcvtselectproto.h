/* The target-selection protocol: what the ground sends the board's
 * mcvtselect in one UDP datagram (docs/ground-station.md). One line of
 * ASCII, fields separated by spaces, numbers with '.' as the decimal point:
 *
 *   MCVT1 SELECT <frame-time> <x> <y> <w> <h>   start a track on this box
 *   MCVT1 POINT <frame-time> <x> <y>            on a box of the board's size around the point
 *   MCVT1 CANCEL                                stop the track
 *
 * <frame-time> names the frame the box was drawn on: its capture time, the
 * microseconds since 1970 UTC that its KLV carries (ST 0601 tag 2); 0: the
 * newest frame. Coordinates are the video's pixels. */
#ifndef MCVT_SELECT_PROTO_H
#define MCVT_SELECT_PROTO_H

#include <glib.h>

G_BEGIN_DECLS

/* A datagram's longest line, its newline included. */
#define MCVT_SELECT_MAX_LENGTH 256

typedef enum {
  MCVT_SELECT_BOX,
  MCVT_SELECT_POINT,
  MCVT_SELECT_CANCEL,
} McvtSelectAction;

typedef struct {
  McvtSelectAction action;
  guint64 frame_time_us;   /* BOX, POINT: the frame; 0: the newest */
  gdouble x, y, w, h;      /* BOX: the box; POINT: x, y the point */
} McvtSelectCommand;

/* Parses the datagram @data of @size bytes (one line, a final newline or
 * CR LF allowed) into @command. FALSE, with the reason in @error (free it
 * with g_free), on anything else: another word or version, a missing or
 * extra field, a number that does not parse or is not finite, a box
 * without area, more than MCVT_SELECT_MAX_LENGTH bytes. */
gboolean mcvt_select_parse (const gchar *data, gsize size, McvtSelectCommand *command,
    gchar **error);

/* The datagram of @command, newline-terminated; free with g_free. */
gchar *mcvt_select_format (const McvtSelectCommand *command);

/* The name of @action as the protocol writes it ("SELECT", ...). */
const gchar *mcvt_select_action_name (McvtSelectAction action);

G_END_DECLS

#endif
