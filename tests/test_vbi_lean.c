/* test_vbi_lean.c - the lean step (vbi_lean.c) leaves the state
 * bit for bit where the general step (bd_vbi_step_advance without it) does.
 *
 * Two workspaces of the same crossing, one with the lean step and one
 * without (w->lean = 0), are stepped side by side over the approach, the
 * bridge and off it: the
 * library's 5-axle 40 t truck on a class-B road with a bump that throws the
 * wheels off the road (contact losses and landings: the steps with an
 * event, which the lean step hands to the general one).  After every step
 * every state the step writes is compared bit for bit: the DOFs and their
 * rates, the multipliers, the contacts (position, road, force, compression,
 * event function, contact state), the vehicles, the time and the counters.
 * A truck with a braking run and one with a rigid tyre are checked not to
 * take the lean step at all.  (Every example's simulate and design output is
 * also unchanged by it: the lead's bitcheck of 24 December.)
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "bridgedyn/road.h"
#include "bridgedyn/vbi.h"
#include "core/vbi_internal.h"
#undef PI /* vbi_internal.h's and the fixture's: the same value */
#include "vbi_fixture.h"

static int same(const double *a, const double *b, size_t n) {
  return memcmp(a, b, n * sizeof *a) == 0;
}

/* Every state of w and r that a step writes, bit for bit. */
static int same_state(const ws_t *a, const ws_t *b, double ta, double tb) {
  int ok = memcmp(&ta, &tb, sizeof ta) == 0 && same(a->u, b->u, a->n) &&
           same(a->v, b->v, a->n) && same(a->a, b->a, a->n) && same(a->lam, b->lam, a->ncon) &&
           a->ncon == b->ncon && a->nloc == b->nloc;
  for (size_t c = 0; c < a->ncont; c++) {
    const contact_t *p = &a->con[c], *q = &b->con[c];
    double va[6] = {p->x, p->r, p->F, p->D, p->g0, p->s1};
    double vb[6] = {q->x, q->r, q->F, q->D, q->g0, q->s1};
    ok &= same(va, vb, 6) && p->contact == q->contact && p->locked == q->locked;
  }
  for (size_t k = 0; k < a->nveh; k++)
    ok &= same(&a->veh[k].x, &b->veh[k].x, 1) && same(&a->veh[k].v, &b->veh[k].v, 1);
  return ok;
}

static bd_road *bumpy_road(void) {
  bd_road_params rp = bd_road_params_default();
  rp.bridge_length = 15.0;
  rp.exit_length = 20.0;
  rp.iso_class = 'B';
  rp.seed = 3;
  bd_road_feature f = bd_road_feature_bump(-60.0, 0.08, 0.6); /* throws the axles off */
  rp.features = &f;
  rp.n_features = 1;
  bd_road *road = NULL;
  bd_error err;
  bd_error_init(&err);
  if (bd_road_build(&rp, 0, &road, &err) != BD_OK) printf("FAIL: road: %s\n", err.message);
  return road;
}

/* Steps both workspaces of vehicle v over the approach, the bridge (loaded
 * at the first step end past the entry) and off it at h; returns the
 * steps taken (0 on a failure), the lean path's count in *n_lean, the
 * contact losses in *losses. */
static size_t side_by_side(const bridge_t *b, const bd_road *road, const bd_vbi_vehicle *v,
                           double h, size_t *n_lean, size_t *losses) {
  bd_vbi_params p = bd_vbi_params_default();
  bd_vbi_bridge br = {b->m, NULL};
  ws_t A, B;
  bd_vbi_result ra, rb;
  memset(&ra, 0, sizeof ra);
  memset(&rb, 0, sizeof rb);
  bd_error err;
  bd_error_init(&err);
  if (bd_vbi_ws_setup(&A, &br, road, v, 1, &p, &err) || bd_vbi_ws_setup(&B, &br, road, v, 1, &p, &err) ||
      bd_vbi_step_initial(&A, &ra, &err) || bd_vbi_step_initial(&B, &rb, &err)) {
    printf("FAIL: set-up: %s\n", err.message);
    return 0;
  }
  B.lean = 0;
  bd_vbi_sink sa = {NULL, NULL, NULL, &ra, 0, NULL}, sb = {NULL, NULL, NULL, &rb, 0, NULL};
  double ta = 0.0, tb = 0.0;
  size_t n = 0, bad = 0, n_bridge = 0, n_bridge_lean = 0, lean0 = 0;
  while (!bd_vbi_vehicle_done(&A, 0) && n < 100000) { /* the approach, the bridge, off it */
    if (!A.active && bd_vbi_entry_distance(&A, 0) <= 0.0) { /* as the time loop does */
      A.active = B.active = 1;
      A.factor_valid = B.factor_valid = 0;
    }
    if (bd_vbi_step_advance(&A, &ta, h, &ra, &sa, &err) ||
        bd_vbi_step_advance(&B, &tb, h, &rb, &sb, &err)) {
      printf("FAIL: step: %s\n", err.message);
      break;
    }
    n++;
    if (A.active) n_bridge++, n_bridge_lean += A.n_lean - lean0;
    lean0 = A.n_lean;
    if (!same_state(&A, &B, ta, tb) || ra.steps != rb.steps || ra.event_cuts != rb.event_cuts ||
        ra.n_contact_loss != rb.n_contact_loss) {
      if (bad++ == 0) printf("  first difference after step %zu (t = %.6f s)\n", n, ta);
    }
  }
  bd_test(bad == 0, "lean and general step: the same state after each of %zu steps (%zu differ)",
          n, bad);
  bd_test(A.active && n_bridge > 0 && n_bridge_lean > n_bridge / 2,
          "the loaded bridge: %zu of its %zu steps lean", n_bridge_lean, n_bridge);
  *n_lean = A.n_lean;
  *losses = ra.n_contact_loss;
  bd_test(B.n_lean == 0, "the reference workspace took no lean step (%zu)", B.n_lean);
  bd_vbi_ws_free(&A);
  bd_vbi_ws_free(&B);
  return n;
}

int main(void) {
  gsl_set_error_handler_off();
  bridge_t b = make_bridge(15.0, 28125.0, 5.655, 0.03, 10);
  bd_road *road = bumpy_road();
  bd_vehicle tr = truck40();
  bd_vbi_vehicle v = bd_vbi_vehicle_default(&tr);
  v.speed = 90.0 / 3.6;
  size_t n_lean = 0, losses = 0;
  size_t n = side_by_side(&b, road, &v, 0.004, &n_lean, &losses);
  bd_test(n > 1000 && n_lean > n / 2 && n_lean < n,
          "the lean step took most steps, the general one the others (%zu of %zu lean)", n_lean,
          n);
  bd_test(losses > 0, "the bump throws wheels off the road: %zu contact losses (events located "
                      "by the general step)", losses);
  /* models the lean step does not take */
  bd_vbi_params p = bd_vbi_params_default();
  bd_vbi_bridge br = {b.m, NULL};
  bd_error err;
  bd_error_init(&err);
  ws_t w;
  bd_vbi_vehicle vb = v;
  vb.braking = 1;
  vb.brake_x = 5.0;
  vb.brake_ratio = 0.5;
  int ok = bd_vbi_ws_setup(&w, &br, road, &vb, 1, &p, &err) == BD_OK;
  bd_test(ok && !w.lean, "a braking truck: the general step only");
  bd_vbi_ws_free(&w);
  bd_vehicle rt = tr;
  rt.tyre[0].rigid = 1;
  bd_vbi_vehicle vr = bd_vbi_vehicle_default(&rt);
  ok = bd_vbi_ws_setup(&w, &br, road, &vr, 1, &p, &err) == BD_OK;
  bd_test(ok && !w.lean, "a rigid tyre: the general step only");
  bd_vbi_ws_free(&w);
  p.integrator = BD_VBI_NEWMARK;
  ok = bd_vbi_ws_setup(&w, &br, road, &v, 1, &p, &err) == BD_OK;
  bd_test(ok && !w.lean, "the Newmark integrator: the general step only");
  bd_vbi_ws_free(&w);
  bd_road_free(road);
  free_bridge(&b);
  return bd_test_summary();
}
