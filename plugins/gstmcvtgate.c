/**
 * SECTION:element-mcvtgate
 * @title: mcvtgate
 *
 * The fourth MCVT stage (docs/architecture.md): the ISLR gate judges the
 * cues' responses (mcvt_tracker_gate) and decides whether the Siamese
 * verifier should check the prediction; the answer goes into the buffer's
 * stage meta for mcvtverify, on the branch of the tee that follows. Frames
 * that carry no track pass untouched.
 *
 * The thresholds are this element's properties but the tracker, made by
 * mcvtfeatures when it starts, applies them: mcvtfeatures asks the stages
 * downstream for them with a custom query ("mcvt-params") before it makes
 * the tracker, and this element answers with its gate-g1, gate-g2 and
 * gate-g3. So they are read when the pipeline starts (from READY).
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvtfeatures init-box=135,95,50,50 ! mcvtcftrack ! mcvtfusion ! mcvtgate gate-g1=100 ! tee name=t ! queue ! mcvtverify ! fakesink t. ! mcvtupdate mode=async ! fakesink
 * ]|
 * A gate that fails on every frame (no ISLR reaches 100 dB): the verifier
 * checks whatever frames it can while the main branch runs on without it.
 */
#include "gstmcvtgate.h"

#include "mcvtcontext.h"
#include "mcvtprops.h"
#include "mcvtstate.h"
#include "mcvtimage.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_gate_debug);
#define GST_CAT_DEFAULT gst_mcvt_gate_debug

/* The defaults are the library's calibrated gate (mcvt_params_init). */

enum {
  PROP_0,
  PROP_GATE_G1,
  PROP_GATE_G2,
  PROP_GATE_G3,
};

G_DEFINE_TYPE (GstMcvtGate, gst_mcvt_gate, GST_TYPE_VIDEO_FILTER);
GST_ELEMENT_REGISTER_DEFINE (mcvtgate, "mcvtgate", GST_RANK_NONE, GST_TYPE_MCVT_GATE);

/* --------------------------------------------------------------- frame */

/* Runs under the context's lock (gst_mcvt_stage_run). */
static void
gate (GstMcvtContext *ctx, GstMcvtStageMeta *meta, const McvtImage *image, gpointer data)
{
  mcvt_tracker_gate (ctx->tracker, &ctx->result);
  /* For the verifier branch, which reads this frame's own meta. */
  meta->needs_verification = ctx->result.needs_verification;
}

static GstFlowReturn
gst_mcvt_gate_transform_frame_ip (GstVideoFilter *filter, GstVideoFrame *frame)
{
  /* The gate judges the responses' ISLRs: no pixels. */
  return gst_mcvt_stage_run (GST_ELEMENT (filter),
      gst_buffer_get_mcvt_stage_meta (frame->buffer), NULL, MCVT_STAGE_FUSED,
      MCVT_STAGE_GATED, gate, NULL);
}

/* mcvtfeatures' "mcvt-params" query, on its way downstream: the
 * thresholds the tracker must be made with. */
static gboolean
gst_mcvt_gate_query (GstBaseTransform *trans, GstPadDirection direction, GstQuery *query)
{
  GstMcvtGate *self = GST_MCVT_GATE (trans);
  GstStructure *s;

  if (direction != GST_PAD_SINK || GST_QUERY_TYPE (query) != GST_QUERY_CUSTOM
      || !gst_structure_has_name (gst_query_get_structure (query), "mcvt-params"))
    return GST_BASE_TRANSFORM_CLASS (gst_mcvt_gate_parent_class)->query (trans, direction,
        query);
  s = gst_query_writable_structure (query);
  GST_OBJECT_LOCK (self);
  gst_structure_set (s, "gate-g1", G_TYPE_DOUBLE, self->gate[0], "gate-g2", G_TYPE_DOUBLE,
      self->gate[1], "gate-g3", G_TYPE_DOUBLE, self->gate[2], NULL);
  GST_OBJECT_UNLOCK (self);
  GST_DEBUG_OBJECT (self, "answered %" GST_PTR_FORMAT, s);
  return TRUE;
}

/* ---------------------------------------------------------- properties */

static void
gst_mcvt_gate_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtGate *self = GST_MCVT_GATE (object);

  if (!mcvt_props_settable (GST_ELEMENT (self), pspec))
    return;
  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_GATE_G1:
    case PROP_GATE_G2:
    case PROP_GATE_G3:
      self->gate[prop_id - PROP_GATE_G1] = g_value_get_double (value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_gate_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtGate *self = GST_MCVT_GATE (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_GATE_G1:
    case PROP_GATE_G2:
    case PROP_GATE_G3:
      g_value_set_double (value, self->gate[prop_id - PROP_GATE_G1]);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_gate_class_init (GstMcvtGateClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  GstVideoFilterClass *filter_class = GST_VIDEO_FILTER_CLASS (klass);
  gobject_class->set_property = gst_mcvt_gate_set_property;
  gobject_class->get_property = gst_mcvt_gate_get_property;

  for (guint i = 0; i < 3; i++)
    g_object_class_install_property (gobject_class, PROP_GATE_G1 + i, mcvt_state_param_gate (i));

  gst_element_class_set_static_metadata (element_class, "MCVT gate stage",
      "Filter/Analyzer/Video",
      "Judges the MCVT cues' responses by their ISLR and marks the frames the verifier "
      "should check. Example: gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! "
      "video/x-raw,width=320,height=240,framerate=120/1 ! mcvtfeatures "
      "init-box=135,95,50,50 ! mcvtcftrack ! mcvtfusion ! mcvtgate gate-g1=100 ! tee name=t "
      "! queue ! mcvtverify ! fakesink t. ! mcvtupdate mode=async ! fakesink",
      "The mcvt project");
  mcvt_image_reader_class_init (trans_class, TRUE);

  trans_class->query = GST_DEBUG_FUNCPTR (gst_mcvt_gate_query);
  filter_class->transform_frame_ip = GST_DEBUG_FUNCPTR (gst_mcvt_gate_transform_frame_ip);

  GST_DEBUG_CATEGORY_INIT (gst_mcvt_gate_debug, "mcvtgate", 0, "MCVT gate stage");
}

static void
gst_mcvt_gate_init (GstMcvtGate *self)
{
  mcvt_image_reader_init (GST_BASE_TRANSFORM (self));
  mcvt_state_default_gate (self->gate);
}
