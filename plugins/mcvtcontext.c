/* The stage elements' shared context and the meta that carries it
 * (mcvtcontext.h). */
#include "mcvtcontext.h"

#include <string.h>

GST_DEBUG_CATEGORY_STATIC (mcvt_context_debug);
#define GST_CAT_DEFAULT mcvt_context_debug

const gchar *
mcvt_stage_name (McvtStage stage)
{
  static const gchar *const names[] = { "idle", "initialised (mcvtfeatures)",
    "untracked (mcvtfeatures)", "extracted (mcvtfeatures)", "responded (mcvtcftrack)",
    "fused (mcvtfusion)", "gated (mcvtgate)"
  };
  return (guint) stage < G_N_ELEMENTS (names) ? names[stage] : "unknown";
}

GstMcvtContext *
gst_mcvt_context_new (const McvtParams *params, McvtError *error)
{
  GstMcvtContext *ctx;
  McvtTracker *tracker;

  g_return_val_if_fail (params->verify == MCVT_VERIFY_GATED && params->external_verifier,
      NULL);
  GST_DEBUG_CATEGORY_INIT (mcvt_context_debug, "mcvtcontext", 0, "MCVT stage context");
  if (!(tracker = mcvt_tracker_new (params, error)))
    return NULL;
  ctx = g_atomic_rc_box_new0 (GstMcvtContext);
  g_mutex_init (&ctx->lock);
  g_cond_init (&ctx->cond);
  ctx->tracker = tracker;
  return ctx;
}

GstMcvtContext *
gst_mcvt_context_ref (GstMcvtContext *ctx)
{
  return g_atomic_rc_box_acquire (ctx);
}

static void
context_clear (GstMcvtContext *ctx)
{
  mcvt_tracker_free (ctx->tracker);
  gst_clear_buffer (&ctx->init_buffer);
  g_cond_clear (&ctx->cond);
  g_mutex_clear (&ctx->lock);
}

void
gst_mcvt_context_unref (GstMcvtContext *ctx)
{
  g_atomic_rc_box_release_full (ctx, (GDestroyNotify) context_clear);
}

static void
drop_track_state (GstMcvtContext *ctx)
{
  ctx->has_mail = FALSE;
  memset (ctx->saved, 0, sizeof ctx->saved);
  ctx->next_saved = 0;
}

void
gst_mcvt_context_start_track (GstMcvtContext *ctx, const GstVideoInfo *info,
    const McvtBox *box)
{
  ctx->epoch++;
  drop_track_state (ctx);
  gst_clear_buffer (&ctx->init_buffer);
  ctx->init_info = *info;
  ctx->init_box = *box;
}

void
gst_mcvt_context_reset (GstMcvtContext *ctx)
{
  /* A new epoch: a verdict still coming for the old track is dropped. */
  ctx->epoch++;
  drop_track_state (ctx);
  gst_clear_buffer (&ctx->init_buffer);
  ctx->stage = MCVT_STAGE_IDLE;
  ctx->reported = GST_MCVT_STATE_NOT_INITIALISED;
  ctx->frame = 0;
}

void
gst_mcvt_context_save (GstMcvtContext *ctx, guint64 frame, const McvtResult *result)
{
  McvtSaved *s = &ctx->saved[ctx->next_saved];

  *s = (McvtSaved) { TRUE, ctx->epoch, frame, *result };
  ctx->next_saved = (ctx->next_saved + 1) % MCVT_CONTEXT_SAVED;
}

const McvtResult *
gst_mcvt_context_saved (GstMcvtContext *ctx, guint64 frame)
{
  for (guint i = 0; i < MCVT_CONTEXT_SAVED; i++)
    if (ctx->saved[i].used && ctx->saved[i].epoch == ctx->epoch && ctx->saved[i].frame == frame)
      return &ctx->saved[i].result;
  return NULL;
}

void
gst_mcvt_context_post (GstMcvtContext *ctx, const McvtMail *mail)
{
  if (ctx->has_mail)
    GST_DEBUG ("verdict on frame %" G_GUINT64_FORMAT " replaced unread by frame %"
        G_GUINT64_FORMAT, ctx->mail.frame, mail->frame);
  ctx->mail = *mail;
  ctx->has_mail = TRUE;
  ctx->seq++;
  g_cond_broadcast (&ctx->cond);
}

gboolean
gst_mcvt_context_take (GstMcvtContext *ctx, McvtMail *mail)
{
  if (!ctx->has_mail)
    return FALSE;
  ctx->has_mail = FALSE;
  if (ctx->mail.epoch != ctx->epoch)
    return FALSE;
  *mail = ctx->mail;
  return TRUE;
}

static void
set_flag (GstMcvtContext *ctx, gboolean *flag, gboolean value)
{
  g_mutex_lock (&ctx->lock);
  *flag = value;
  g_cond_broadcast (&ctx->cond);
  g_mutex_unlock (&ctx->lock);
}

gboolean
gst_mcvt_context_follow (GstObject *owner, GstMcvtContext **slot, GstMcvtContext *ctx)
{
  /* The streaming thread is the only writer: reading without the lock is
   * safe here, and most frames change nothing. */
  if (*slot == ctx)
    return FALSE;
  GST_OBJECT_LOCK (owner);
  g_clear_pointer (slot, gst_mcvt_context_unref);
  *slot = gst_mcvt_context_ref (ctx);
  GST_OBJECT_UNLOCK (owner);
  return TRUE;
}

void
gst_mcvt_context_set_flag_of (GstObject *owner, GstMcvtContext *const *slot,
    glong flag_offset, gboolean value)
{
  GstMcvtContext *ctx = NULL;

  GST_OBJECT_LOCK (owner);
  if (*slot)
    ctx = gst_mcvt_context_ref (*slot);
  GST_OBJECT_UNLOCK (owner);
  if (!ctx)
    return;
  set_flag (ctx, G_STRUCT_MEMBER_P (ctx, flag_offset), value);
  gst_mcvt_context_unref (ctx);
}

/* ------------------------------------------------------- the stage meta */

GType
gst_mcvt_stage_meta_api_get_type (void)
{
  /* No tags: the meta says nothing about pixels, any element that copies
   * metadata may copy it (it only matters between the stages). */
  static const gchar *tags[] = { NULL };
  static GType type = 0;

  if (g_once_init_enter (&type))
    g_once_init_leave (&type, gst_meta_api_type_register ("GstMcvtStageMetaAPI", tags));
  return type;
}

static gboolean
stage_meta_init (GstMeta *meta, gpointer params, GstBuffer *buffer)
{
  GstMcvtStageMeta *m = (GstMcvtStageMeta *) meta;

  m->ctx = NULL;
  m->epoch = 0;
  m->frame = 0;
  m->track_id = 0;
  m->kind = MCVT_FRAME_UNTRACKED;
  m->box = (McvtBox) { 0 };
  m->needs_verification = FALSE;
  return TRUE;
}

static void
stage_meta_free (GstMeta *meta, GstBuffer *buffer)
{
  GstMcvtStageMeta *m = (GstMcvtStageMeta *) meta;

  if (m->ctx)
    gst_mcvt_context_unref (m->ctx);
}

static gboolean
stage_meta_transform (GstBuffer *dest, GstMeta *meta, GstBuffer *buffer, GQuark type,
    gpointer data)
{
  const GstMcvtStageMeta *src = (const GstMcvtStageMeta *) meta;
  GstMcvtStageMeta *out;

  if (!GST_META_TRANSFORM_IS_COPY (type))
    return FALSE;
  /* The copy holds its own reference to the context. */
  out = gst_buffer_add_mcvt_stage_meta (dest, src->ctx);
  out->epoch = src->epoch;
  out->frame = src->frame;
  out->track_id = src->track_id;
  out->kind = src->kind;
  out->box = src->box;
  out->needs_verification = src->needs_verification;
  return TRUE;
}

const GstMetaInfo *
gst_mcvt_stage_meta_get_info (void)
{
  static const GstMetaInfo *info = NULL;

  if (g_once_init_enter ((GstMetaInfo **) & info)) {
    const GstMetaInfo *i = gst_meta_register (GST_MCVT_STAGE_META_API_TYPE,
        "GstMcvtStageMeta", sizeof (GstMcvtStageMeta), stage_meta_init, stage_meta_free,
        stage_meta_transform);
    g_once_init_leave ((GstMetaInfo **) & info, (GstMetaInfo *) i);
  }
  return info;
}

GstMcvtStageMeta *
gst_buffer_add_mcvt_stage_meta (GstBuffer *buffer, GstMcvtContext *ctx)
{
  GstMcvtStageMeta *m = (GstMcvtStageMeta *)
      gst_buffer_add_meta (buffer, gst_mcvt_stage_meta_get_info (), NULL);

  m->ctx = gst_mcvt_context_ref (ctx);
  return m;
}

/* ---------------------------------------------- the stages in between */

gboolean
gst_mcvt_stage_check (GstElement *element, GstMcvtContext *ctx,
    const GstMcvtStageMeta *meta, McvtStage before)
{
  if (meta->epoch == ctx->epoch && meta->frame == ctx->frame && ctx->stage == before
      && ctx->thread != g_thread_self ()) {
    GST_ELEMENT_ERROR (element, STREAM, FAILED, ("MCVT stages out of order"),
        ("frame %" G_GUINT64_FORMAT " reached %s on another thread than mcvtfeatures' "
            "(a queue between the stages): the stage elements must run one after the "
            "other on one thread, mcvtupdate on the main branch of the tee", meta->frame,
            GST_ELEMENT_NAME (element)));
    return FALSE;
  }
  if (meta->epoch == ctx->epoch && meta->frame == ctx->frame && ctx->stage == before)
    return TRUE;
  GST_ELEMENT_ERROR (element, STREAM, FAILED, ("MCVT stages out of order"),
      ("frame %" G_GUINT64_FORMAT " (track %u) reached %s while the context holds frame %"
          G_GUINT64_FORMAT " (track %u) at stage %s, not %s: the stage elements must run "
          "one after the other on one thread (no queue between them, mcvtupdate on the "
          "main branch of the tee)", meta->frame, meta->epoch, GST_ELEMENT_NAME (element),
          ctx->frame, ctx->epoch, mcvt_stage_name (ctx->stage), mcvt_stage_name (before)));
  return FALSE;
}

GstFlowReturn
gst_mcvt_stage_run (GstElement *element, GstMcvtStageMeta *meta, const McvtImage *image,
    McvtStage before, McvtStage after, McvtStageFunc run, gpointer data)
{
  GstMcvtContext *ctx;

  if (!meta)
    return gst_mcvt_stage_missing (element);
  if (meta->kind != MCVT_FRAME_TRACKED)
    return GST_FLOW_OK;
  ctx = meta->ctx;
  g_mutex_lock (&ctx->lock);
  if (!gst_mcvt_stage_check (element, ctx, meta, before)) {
    g_mutex_unlock (&ctx->lock);
    return GST_FLOW_ERROR;
  }
  run (ctx, meta, image, data);
  ctx->stage = after;
  g_mutex_unlock (&ctx->lock);
  return GST_FLOW_OK;
}

GstFlowReturn
gst_mcvt_stage_missing (GstElement *element)
{
  GST_ELEMENT_ERROR (element, STREAM, FAILED, ("MCVT stages out of order"),
      ("a frame reached %s without the stage meta mcvtfeatures adds to every frame: the "
          "stages run as mcvtfeatures ! mcvtcftrack ! mcvtfusion ! mcvtgate ! tee, with "
          "mcvtupdate on its main branch and mcvtverify on the other (or use mcvtbin), "
          "with no element between them", GST_ELEMENT_NAME (element)));
  return GST_FLOW_ERROR;
}
