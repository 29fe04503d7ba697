/* The per-track context the MCVT stage elements share (docs/architecture.md).
 *
 * mcvtfeatures creates it when it starts; every buffer of the track carries
 * it in a GstMcvtStageMeta, which is how the other stages find it. It holds
 * the one McvtTracker (verify = GATED, external_verifier = 1: the tracker
 * decides when to verify, the mcvtverify element verifies), the result of
 * the frame going through the stages, the first frame of the track for the
 * verifier, and the verdict mailbox the verifier posts into from its own
 * thread. Everything in it is under @lock; @cond is signalled when a
 * verdict is posted or a wait must end (flush, stop, the verifier's EOS). */
#ifndef MCVT_CONTEXT_H
#define MCVT_CONTEXT_H

#include <gst/base/gstbasetransform.h>
#include <gst/video/video.h>

#include "gstmcvtmeta.h"
#include "mcvt.h"

G_BEGIN_DECLS

/* How far the frame in the stages has come. Each stage element checks that
 * the frame it gets is the context's frame and that the stage before it ran:
 * a queue between two stages would let frame n+1 reach mcvtfeatures before
 * mcvtupdate finished frame n, and the tracker would mix the two frames. */
typedef enum {
  MCVT_STAGE_IDLE,          /* no frame in the stages (start, flush, after mcvtupdate) */
  MCVT_STAGE_INITIALISED,   /* mcvtfeatures started the track on the frame */
  MCVT_STAGE_UNTRACKED,     /* mcvtfeatures let the frame through without a track */
  MCVT_STAGE_EXTRACTED,     /* mcvt_tracker_extract */
  MCVT_STAGE_RESPONDED,     /* mcvt_tracker_respond */
  MCVT_STAGE_FUSED,         /* mcvt_tracker_fuse */
  MCVT_STAGE_GATED,         /* mcvt_tracker_gate; mcvtupdate finishes it */
} McvtStage;

const gchar *mcvt_stage_name (McvtStage stage);

/* A verifier's answer about one frame. */
typedef struct {
  guint epoch;              /* the track it is for (GstMcvtContext.epoch then) */
  guint64 frame;
  gboolean valid;           /* FALSE: the verifier could not check (no target, an error) */
  McvtVerdict verdict;
} McvtMail;

/* How many finished results of frames sent for verification are kept for
 * their late verdicts (async mode). A verdict older than this many such
 * frames is dropped. */
#define MCVT_CONTEXT_SAVED 16

typedef struct {
  gboolean used;
  guint epoch;
  guint64 frame;
  McvtResult result;        /* as mcvt_tracker_finish() left it */
} McvtSaved;

typedef struct {
  GMutex lock;
  GCond cond;

  McvtTracker *tracker;

  /* The frame in the stages. */
  guint epoch;              /* counts the track's (re)starts */
  guint64 frame;
  McvtStage stage;
  GThread *thread;          /* the streaming thread mcvtfeatures ran the frame on: the
                             * main path's stages must run on it (not through a queue) */
  McvtResult result;
  GstMcvtState reported;    /* what mcvtupdate reported on the last finished frame, for
                             * mcvtfeatures' init-roi-policy (with result.box) */

  /* The frame the current track started on, for the verifier's target. */
  GstBuffer *init_buffer;
  GstVideoInfo init_info;
  McvtBox init_box;

  /* The mailbox: one verdict, the latest; @seq counts the posts. */
  gboolean has_mail;
  McvtMail mail;
  guint64 seq;
  gboolean in_flight;       /* a verification runs (at most one) */
  gboolean waking;          /* set by mcvtupdate: its waits end at once (flush, stop) */
  gboolean verifier_gone;   /* set by mcvtverify: no verdict will come (EOS, stop) */

  McvtSaved saved[MCVT_CONTEXT_SAVED];
  guint next_saved;
} GstMcvtContext;

/* A context around a tracker made from @params, which must ask for
 * verify = GATED and external_verifier = 1. NULL on error, in @error (the
 * library's message names the Color-Names table it could not read). */
GstMcvtContext *gst_mcvt_context_new (const McvtParams *params, McvtError *error);
GstMcvtContext *gst_mcvt_context_ref (GstMcvtContext *ctx);
void gst_mcvt_context_unref (GstMcvtContext *ctx);

/* Call with the lock held. A new track starts on a frame of @info at @box:
 * the epoch is counted up, the mailbox, the saved results and the init
 * frame of the old track are dropped. The caller then stores the new init
 * frame in init_buffer. */
void gst_mcvt_context_start_track (GstMcvtContext *ctx, const GstVideoInfo *info,
    const McvtBox *box);

/* Call with the lock held. Back to no track (flush, restart, cancel). */
void gst_mcvt_context_reset (GstMcvtContext *ctx);

/* Call with the lock held. Keeps @result of @frame for a late verdict. */
void gst_mcvt_context_save (GstMcvtContext *ctx, guint64 frame, const McvtResult *result);

/* Call with the lock held. The saved result of the current track's @frame,
 * or NULL. */
const McvtResult *gst_mcvt_context_saved (GstMcvtContext *ctx, guint64 frame);

/* Call with the lock held. Puts @mail in the mailbox (replacing an unread
 * one) and wakes the waiters. */
void gst_mcvt_context_post (GstMcvtContext *ctx, const McvtMail *mail);

/* Call with the lock held. Takes the mail out of the box into @mail; FALSE
 * when there is none for the current track. */
gboolean gst_mcvt_context_take (GstMcvtContext *ctx, McvtMail *mail);

/* An element's reference to the context of the frames it sees: makes
 * *@slot (written by the streaming thread only, read elsewhere under
 * @owner's object lock) refer to @ctx. Returns TRUE when it changed. */
gboolean gst_mcvt_context_follow (GstObject *owner, GstMcvtContext **slot,
    GstMcvtContext *ctx);

/* Sets a flag of the context in *@slot, if there is one (from any thread),
 * under the context's lock, and wakes the waiters; @flag_offset is
 * G_STRUCT_OFFSET (GstMcvtContext, waking) or (..., verifier_gone). */
void gst_mcvt_context_set_flag_of (GstObject *owner, GstMcvtContext *const *slot,
    glong flag_offset, gboolean value);

/* ------------------------------------------------------- the stage meta */

/* What a frame is to the track. */
typedef enum {
  MCVT_FRAME_UNTRACKED,     /* no track on it */
  MCVT_FRAME_INIT,          /* the track (re)starts on it, at @box */
  MCVT_FRAME_TRACKED,       /* the stages track it; @box is the prediction once fused */
} McvtFrameKind;

/* On every buffer mcvtfeatures lets through: the context (a reference) and
 * what the verifier branch, which may run frames behind, must know about
 * this very frame. mcvtupdate takes it off its output. */
typedef struct {
  GstMeta meta;
  GstMcvtContext *ctx;
  guint epoch;
  guint64 frame;
  guint track_id;
  McvtFrameKind kind;
  McvtBox box;
  gboolean needs_verification;  /* set by mcvtgate */
} GstMcvtStageMeta;

GType gst_mcvt_stage_meta_api_get_type (void);
#define GST_MCVT_STAGE_META_API_TYPE (gst_mcvt_stage_meta_api_get_type ())
const GstMetaInfo *gst_mcvt_stage_meta_get_info (void);

/* Adds the meta with a reference to @ctx to the writable @buffer. */
GstMcvtStageMeta *gst_buffer_add_mcvt_stage_meta (GstBuffer *buffer, GstMcvtContext *ctx);

#define gst_buffer_get_mcvt_stage_meta(b) \
  ((GstMcvtStageMeta *) gst_buffer_get_meta ((b), GST_MCVT_STAGE_META_API_TYPE))

/* ---------------------------------------------- the stages in between */

/* For mcvtcftrack, mcvtfusion and mcvtgate: checks that @meta's frame is
 * the context's and at @before (an element error on @element otherwise),
 * then runs @run on it under the lock and moves it to @after. Frames that
 * are not tracked pass; a frame without a stage meta is an element error
 * (gst_mcvt_stage_missing()). @image is NULL for the stages that read no
 * pixels. */
typedef void (*McvtStageFunc) (GstMcvtContext *ctx, GstMcvtStageMeta *meta,
    const McvtImage *image, gpointer data);

GstFlowReturn gst_mcvt_stage_run (GstElement *element, GstMcvtStageMeta *meta,
    const McvtImage *image, McvtStage before, McvtStage after, McvtStageFunc run,
    gpointer data);

/* Call with the lock held, from a stage of the main path (mcvtcftrack,
 * mcvtfusion, mcvtgate, mcvtupdate). Whether @meta's frame is the one in
 * the stages, at @before, and on the thread mcvtfeatures ran it on; posts
 * an element error on @element when not. The thread makes the check
 * independent of timing: a queue between two stages fails on its first
 * frame, on a file as on a live source. */
gboolean gst_mcvt_stage_check (GstElement *element, GstMcvtContext *ctx,
    const GstMcvtStageMeta *meta, McvtStage before);

/* A frame reached @element without the stage meta mcvtfeatures adds to
 * every frame: no mcvtfeatures upstream, or an element between that drops
 * metas. Posts the element error and returns GST_FLOW_ERROR. */
GstFlowReturn gst_mcvt_stage_missing (GstElement *element);

G_END_DECLS

#endif
