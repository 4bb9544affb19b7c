/* test_input_vehicles.c - vehicles, traffic, road and the new analysis keys
 * of the input reader (src/io/input*.c), the vehicle layout reader
 * (src/io/vehicle_io.c) and the model helpers of src/core/model.c.
 *
 * Happy paths check that every value lands in bd_model in SI: unit
 * conversions are exact definitions (kip = 4448.2216152605 N, ft = 0.3048 m,
 * g = 9.80665 m/s^2), so the tolerance is 1e-12 relative; derived vehicle
 * values are closed forms of vehicle.h (k = m (2 pi f)^2, [HumarKashif1993] eq. 6;
 * two-axle loads W/2 each at a1 = 1/2), same tolerance.  Every new
 * validation rule has a negative test on the status, err.where (JSON path)
 * and a message fragment with the value and unit.  The library and the
 * examples are iterated from their directories, so a new file is tested
 * without editing this file.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/input.h"
#include "bridgedyn/rules.h"
#include "bridgedyn/vehicle_io.h"
#include "harness.h"

static const double tol = 1e-12;
static const double kip = 4448.2216152605; /* [N], exact by definition */
static const double g = 9.80665;           /* [m/s^2] */
static const double pi = 3.14159265358979323846;

static bd_model model; /* large (road arrays): static */

static char *dq(const char *s) {
  size_t n = strlen(s);
  char *t = malloc(n + 1);
  for (size_t i = 0; i <= n; ++i) t[i] = s[i] == '\'' ? '"' : s[i];
  return t;
}

#define BRIDGE "'bridge':{'spans':['20 m'],'section':{'EI':'7e10 N*m^2','mass_per_length':'20000 kg/m'}}"
#define FORCES "{'axles':[{'load':'100 kN'}]}"

/* {bridge, REST, speeds} with ' for " ; name sets the base directory. */
static bd_status parse_in(const char *rest, const char *name, bd_error *err) {
  char buf[8192];
  snprintf(buf, sizeof buf, "{" BRIDGE ",'speeds':['20 m/s'],%s}", rest);
  char *t = dq(buf);
  bd_error_init(err);
  bd_status st = bd_input_parse(t, name ? name : "test.json", &model, err);
  free(t);
  return st;
}

static int ok(const char *rest, const char *what) {
  bd_error err;
  bd_status st = parse_in(rest, NULL, &err);
  char msg[1400];
  bd_error_format(&err, msg, sizeof msg);
  bd_test_int(st, BD_OK, "%s parses (%s)", what, msg);
  return st == BD_OK;
}

static void bad_named(const char *rest, const char *name, const char *where, const char *frag,
                      const char *what) {
  bd_error err;
  bd_status st = parse_in(rest, name, &err);
  bd_test_int(st, BD_ERR_INPUT, "%s: status", what);
  bd_test_contains(err.where, where, "%s: where '%s'", what, err.where);
  bd_test_contains(err.message, frag, "%s: message '%s'", what, err.message);
}

static void bad(const char *rest, const char *where, const char *frag, const char *what) {
  bad_named(rest, NULL, where, frag, what);
}

/* ---- the library and the examples ---- */

static size_t json_files(const char *dir, char names[][128], size_t max) {
  DIR *d = opendir(dir);
  size_t n = 0;
  if (!d) return 0;
  for (struct dirent *e; (e = readdir(d)) && n < max;) {
    size_t len = strlen(e->d_name);
    if (len > 5 && len < 120 && strcmp(e->d_name + len - 5, ".json") == 0) {
      snprintf(names[n++], 128, "%s", e->d_name);
    }
  }
  closedir(d);
  return n;
}

static void test_library_files(void) {
  char dir[1100], names[64][128];
  snprintf(dir, sizeof dir, "%s/vehicles", bd_rules_default_dir());
  size_t n = json_files(dir, names, 64);
  /* six files are documented in the issue (hs20-44, h20-s16, truck5 x 4) */
  bd_test(n >= 6, "rules/vehicles holds %zu files (>= 6)", n);
  for (size_t i = 0; i < n; ++i) {
    char path[1300], name[128] = "";
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    bd_vehicle v;
    bd_error err;
    bd_error_init(&err);
    bd_status st = bd_vehicle_io_load(path, &v, name, sizeof name, &err);
    bd_test_int(st, BD_OK, "library %s loads (%s: %s)", names[i], err.where, err.message);
    if (st != BD_OK) continue;
    bd_error_init(&err);
    bd_test_int(bd_vehicle_check(&v, "$", &err), BD_OK, "library %s passes bd_vehicle_check",
                names[i]);
    bd_test(name[0] != '\0' && (v.n_bodies >= 1 || v.loads_given),
            "library %s: named, has a body or is constant forces with loads", names[i]);
  }
  /* values land in SI: hs20-44-gupta1980 against the [GuptaTraillNash1980] numbers */
  bd_vehicle v;
  bd_error err;
  bd_error_init(&err);
  char path[1300];
  snprintf(path, sizeof path, "%s/hs20-44-gupta1980.json", dir);
  if (bd_vehicle_io_load(path, &v, NULL, 0, &err) == BD_OK) {
    bd_test_rel(v.body[0].mass, 29030.0, tol, "hs20-44: body mass ([GuptaTraillNash1980])");
    bd_test_rel(v.axle[1].x, 4.267, tol, "hs20-44: axle spacing");
    bd_test_rel(v.suspension[0].friction, 21350.0, tol, "hs20-44: friction limit");
    bd_test_rel(v.tyre[1].stiffness, 7.003e6, tol, "hs20-44: tyre stiffness");
    bd_test_int(v.loads_given, 1, "hs20-44: loads given");
    bd_test_rel(v.static_load[0], 142336.0, tol, "hs20-44: static load");
  }
}

static void test_library_errors(void) {
  bd_vehicle v;
  bd_error err;
  bd_error_init(&err);
  bd_status st = bd_vehicle_io_load("tests/data/input/no-such-vehicle.json", &v, NULL, 0, &err);
  bd_test_int(st, BD_ERR_IO, "missing library file: BD_ERR_IO");
  bd_test_contains(err.file, "no-such-vehicle.json", "missing library file: file named");
  bd_error_init(&err);
  st = bd_vehicle_io_load("tests/data/input/vehicle-bad-tyre.json", &v, NULL, 0, &err);
  bd_test_int(st, BD_ERR_INPUT, "bad library file: BD_ERR_INPUT");
  bd_test_contains(err.file, "vehicle-bad-tyre.json", "bad library file: file '%s'", err.file);
  /* the input file's reader: the member's own path (main: "$" and the path in the text) */
  bd_test_contains(err.where, "$.axles[1].tyre.stiffness", "bad library file: where '%s'",
                   err.where);
  bd_test_contains(err.message, "must be > 0 N/m, got -5 N/m",
                   "bad library file: message '%s'", err.message);
  bd_error_init(&err);
  st = bd_vehicle_io_load("tests/data/input/vehicle-bad-key.json", &v, NULL, 0, &err);
  bd_test_int(st, BD_ERR_INPUT, "library unknown key: status");
  bd_test_contains(err.where, "$.axles[0].tyre.stifness", "library unknown key: where '%s'",
                   err.where);
  bd_test_contains(err.message, "unknown key 'stifness'", "library unknown key: message");
}

static void test_examples(void) {
  char names[64][128];
  size_t n = json_files("examples", names, 64);
  bd_test(n >= 20, "examples: %zu files (>= 20)", n);
  for (size_t i = 0; i < n; ++i) {
    char path[300];
    if (strncmp(names[i], "study-", 6) == 0) continue; /* study files (bridgedyn study) */
    snprintf(path, sizeof path, "examples/%s", names[i]);
    bd_error err;
    bd_error_init(&err);
    bd_status st = bd_input_load(path, &model, &err);
    char msg[1400];
    bd_error_format(&err, msg, sizeof msg);
    bd_test_int(st, BD_OK, "example %s loads (%s)", names[i], msg);
  }
  bd_error err;
  bd_error_init(&err);
  if (bd_input_load("examples/measured-profile.json", &model, &err) == BD_OK) {
    bd_test(model.road.n_measured > 100, "measured example: %zu points", model.road.n_measured);
    bd_test_rel(model.road.measured_x[0], -30.0, tol, "measured example: first x -30 m");
  }
  bd_error_init(&err);
  if (bd_input_load("examples/humar1993-sprung-mass.json", &model, &err) == BD_OK) {
    /* [HumarKashif1993] Table 1 (3 digits): kappa = m_v / (m L) = 0.372, f_b = 4.42 Hz, and
     * phi = f_v / f_b = 0.62; f_b of a simple span: (pi / 2 L^2) sqrt(EI / m) */
    double L = model.bridge.span[0], mb = model.bridge.segment[0].mass;
    double mv = model.vehicles[0].vehicle.body[0].mass;
    double fb = pi / (2 * L * L) * sqrt(model.bridge.segment[0].EI / mb);
    double fv = model.vehicles[0].vehicle.suspension[0].stiffness / mv;
    fv = sqrt(fv) / (2 * pi);
    bd_test_rel(mv / (mb * L), 0.372, 2e-3, "humar example: kappa 0.372 ([HumarKashif1993] Table 1)");
    bd_test_rel(fb, 4.42, 1e-3, "humar example: f_b 4.42 Hz ([HumarKashif1993] Table 1)");
    bd_test_rel(fv / fb, 0.62, 5e-3, "humar example: phi 0.62 ([HumarKashif1993] Table 1)");
    bd_test_rel(mb * L * g, 322 * kip, 1e-3, "humar example: bridge weight 322 kip");
  }
  bd_error_init(&err);
  if (bd_input_load("examples/gupta1980-ramp.json", &model, &err) == BD_OK) {
    bd_test_int((long)model.road.n_features, 1, "gupta ramp example: one ramp");
    bd_test_rel(model.road.feature[0].height, 0.02743, tol, "gupta ramp example: g* 27.43 mm");
    bd_test_abs(model.road.feature[0].position, 0.0, 0, "gupta ramp example: top at entry");
    bd_test_rel(model.speeds.v[0], 20 * 0.3048, tol, "gupta ramp example: 20 ft/s");
    bd_test_rel(model.speeds.v[model.speeds.n - 1], 50 * 0.3048, tol, "gupta: 50 ft/s");
  }
  bd_error_init(&err);
  if (bd_input_load("examples/truck5-slab15-iso-a.json", &model, &err) == BD_OK) {
    bd_test_int(model.road.params.iso_class, 'A', "iso-a example: class A");
    bd_test_int((long)model.road.n_profiles, 15, "iso-a example: 15 profiles");
    bd_test_int((long)model.road.params.seed, 7, "iso-a example: seed 7");
    bd_test_int((long)model.speeds.n, 5, "iso-a example: 40..120 step 20: 5 speeds");
  }
}

/* ---- vehicle models ---- */

static void test_forces(void) {
  if (!ok("'vehicle':{'axles':[{'load':'100 kN'},{'load':'50 kN','offset':'4 m'}]}", "forces"))
    return;
  const bd_vehicle_entry *e = &model.vehicles[0];
  bd_test_int((long)model.n_vehicles, 1, "forces: 1 vehicle");
  bd_test_int(e->model, BD_VMODEL_FORCES, "forces: model");
  bd_test_int((long)e->vehicle.n_axles, 2, "forces: bd_vehicle filled");
  bd_test_int((long)e->vehicle.n_bodies, 0, "forces: no bodies");
  bd_test_rel(e->vehicle.static_load[1], 5e4, tol, "forces: bd_vehicle load");
  bd_test_rel(e->vehicle.axle[1].x, 4.0, tol, "forces: bd_vehicle offset");
  bd_test_rel(model.vehicle.load[0], 1e5, tol, "forces: bd_force_vehicle load");
  bd_test_int(e->direction, 1, "forces: direction default +1");
  bd_test_int(e->has_start, 0, "forces: no start");
  bd_test_int(e->has_speed, 0, "forces: sweep speed");
  bd_test_int(e->braking, 0, "forces: no braking");
  bd_test_rel(e->brake_ratio, 0.6, 0, "forces: brake ratio default 0.6");
  bd_test_rel(e->brake_rise_time, 0.5, 0, "forces: rise time default 0.5 s");
  bd_test(bd_model_is_moving_force(&model), "forces, smooth: moving force");
  /* 12 axles fit bd_force_vehicle (32) but not bd_vehicle (10): moving force only */
  char axles[2000] = "";
  for (int i = 0; i < 12; ++i) {
    char a[64];
    snprintf(a, sizeof a, "%s{'load':'10 kN','offset':'%d m'}", i ? "," : "", i);
    strcat(axles, a);
  }
  char rest[2400];
  snprintf(rest, sizeof rest, "'vehicle':{'axles':[%s]}", axles);
  if (ok(rest, "12 forces")) {
    bd_test_int((long)model.vehicle.n_axles, 12, "12 forces: all in bd_force_vehicle");
    bd_test(bd_model_is_moving_force(&model), "12 forces: moving force");
  }
  snprintf(rest, sizeof rest, "'vehicle':{'axles':[%s]},'road':{'class':'A'}", axles);
  bad(rest, "$.vehicle.axles", "at most 10 axles", "12 forces on a rough road");
}

static void test_sprung_mass(void) {
  if (!ok("'vehicle':{'model':'sprung_mass','mass':'120 kip','frequency':'2.75 Hz',"
          "'damping_ratio':0.02}",
          "sprung mass"))
    return;
  const bd_vehicle *v = &model.vehicles[0].vehicle;
  double m = 120 * kip / g, w = 2 * pi * 2.75;
  bd_test_int(model.vehicles[0].model, BD_VMODEL_SPRUNG_MASS, "sprung: model");
  bd_test_rel(v->body[0].mass, m, tol, "sprung: 120 kip weight / g");
  bd_test_rel(v->suspension[0].stiffness, m * w * w, tol, "sprung: k = m (2 pi f)^2");
  bd_test_rel(v->suspension[0].damping, 2 * 0.02 * m * w, tol, "sprung: c = 2 zeta m w");
  bd_test_int((long)model.vehicle.n_axles, 1, "sprung: force vehicle 1 axle");
  bd_test_rel(model.vehicle.load[0], 120 * kip, 1e-12, "sprung: static load = weight");
  bd_test(!bd_model_is_moving_force(&model), "sprung: not moving force");
  ok("'vehicle':{'model':'sprung_mass','mass':'54431 kg','frequency':3}", "sprung mass in kg");
  bd_test_rel(model.vehicles[0].vehicle.body[0].mass, 54431.0, tol, "sprung: mass in kg");
  bd_test_contains(model.vehicles[0].name, "sprung_mass", "sprung: default name = model");
}

static void test_quarter_car(void) {
  if (!ok("'vehicle':{'model':'quarter_car','name':'qc','sprung_mass':'10000 kg',"
          "'unsprung_mass':'1000 kg','suspension_stiffness':'400 kN/m',"
          "'suspension_damping':'10 kN*s/m','tyre_stiffness':'1750 kN/m',"
          "'tyre_damping':'3 kN*s/m'}",
          "quarter car"))
    return;
  const bd_vehicle *v = &model.vehicles[0].vehicle;
  bd_test_rel(v->body[0].mass, 1e4, tol, "quarter car: sprung mass");
  bd_test_rel(v->axle[0].mass, 1e3, tol, "quarter car: unsprung mass");
  bd_test_rel(v->suspension[0].stiffness, 4e5, tol, "quarter car: k_s");
  bd_test_rel(v->suspension[0].damping, 1e4, tol, "quarter car: c_s");
  bd_test_rel(v->tyre[0].stiffness, 1.75e6, tol, "quarter car: k_t");
  bd_test_rel(v->tyre[0].damping, 3e3, tol, "quarter car: c_t");
  bd_test_rel(model.vehicle.load[0], 11000 * g, 1e-9, "quarter car: static load (m_s + m_u) g");
  bd_test_contains(model.vehicles[0].name, "qc", "quarter car: name");
}

static void test_two_axle(void) {
  if (!ok("'vehicle':{'model':'two_axle','mass':'20000 kg','frequency':'3 Hz',"
          "'damping_ratio':0.05,'axle_spacing':'14 ft','pitch_index':1.5}",
          "two axle"))
    return;
  const bd_vehicle *v = &model.vehicles[0].vehicle;
  bd_test_int((long)v->n_axles, 2, "two axle: 2 axles");
  bd_test_rel(v->axle[1].x - v->axle[0].x, 14 * 0.3048, tol, "two axle: spacing 14 ft");
  bd_test_rel(model.vehicle.load[0], 1e4 * g, 1e-9, "two axle: front load W/2 at a1 = 1/2");
  bd_test_rel(model.vehicle.load[1], 1e4 * g, 1e-9, "two axle: rear load W/2");
  bd_test_rel(model.vehicle.offset[1], 14 * 0.3048, tol, "two axle: force vehicle offset");
  /* vehicle.h: I_theta = m S^2 (a1^2 + a2^2) / (2 I^) = m S^2 / (4 I^) at a1 = 1/2 */
  double S = 14 * 0.3048;
  bd_test_rel(v->body[0].pitch_inertia, 2e4 * S * S / (4 * 1.5), 1e-12, "two axle: I_theta");
}

static void test_library_and_general(void) {
  if (ok("'vehicle':{'model':'library','id':'truck5-40t','start':'-30 m'}", "library")) {
    const bd_vehicle_entry *e = &model.vehicles[0];
    bd_test_int(e->model, BD_VMODEL_LIBRARY, "library: model");
    bd_test_contains(e->library_id, "truck5-40t", "library: id");
    bd_test_contains(e->name, "40 t", "library: name from the file");
    bd_test_int((long)e->vehicle.n_axles, 5, "library: 5 axles");
    bd_test_int((long)e->vehicle.n_joints, 1, "library: fifth wheel");
    bd_test_rel(model.vehicle.load[0], 68646.55, tol, "library: first static load as given");
    bd_test_rel(model.vehicle.offset[4], e->vehicle.axle[4].x, tol, "library: offsets");
    bd_test_rel(e->start_x, -30.0, tol, "library: start");
    bd_test_int(e->has_start, 1, "library: has start");
  }
  if (ok("'vehicle':{'model':'general','name':'g','bodies':[{'mass':'10 t','pitch_inertia':"
         "'2e4 kg*m^2','x_cg':'2 m','h_cg':'1 m'}],'axles':[{'x':0,'mass':'500 kg',"
         "'suspension':{'stiffness':'300 kN/m','damping':'5 kN*s/m'},'tyre':{'stiffness':"
         "'1500 kN/m'}},{'x':'4 m','suspension':{'stiffness':'300 kN/m','friction':'1 kN'},"
         "'tyre':{'rigid':true}}]}",
         "general")) {
    const bd_vehicle *v = &model.vehicles[0].vehicle;
    bd_test_int(model.vehicles[0].model, BD_VMODEL_GENERAL, "general: model");
    bd_test_rel(v->body[0].mass, 1e4, tol, "general: 10 t");
    bd_test_rel(v->body[0].pitch_inertia, 2e4, tol, "general: pitch inertia");
    bd_test_rel(v->axle[0].mass, 500, tol, "general: axle mass");
    bd_test_rel(v->suspension[1].friction, 1e3, tol, "general: friction");
    bd_test_int(v->tyre[1].rigid, 1, "general: rigid tyre");
    bd_test_int(v->loads_given, 0, "general: loads computed");
    /* equilibrium: body 10 t at 2 m between axles at 0 and 4 m: 5 t each + axle 500 kg */
    bd_test_rel(model.vehicle.load[0], 5500 * g, 1e-9, "general: front static load");
    bd_test_rel(model.vehicle.load[1], 5000 * g, 1e-9, "general: rear static load");
  }
  /* the rules directory can be overridden */
  bd_input_options opt = bd_input_options_default();
  opt.rules_dir = "tests/data/input/no-rules";
  char *t = dq("{" BRIDGE ",'speeds':[1],'vehicle':{'model':'library','id':'truck5-40t'}}");
  bd_error err;
  bd_error_init(&err);
  bd_status st = bd_input_parse_opts(t, "test.json", &opt, &model, &err);
  free(t);
  bd_test_int(st, BD_ERR_INPUT, "rules_dir override: id not found there");
  bd_test_contains(err.message, "tests/data/input/no-rules/vehicles/truck5-40t.json",
                   "rules_dir override: message names the file '%s'", err.message);
  /* a broken library file: the error names that file and its JSON path */
  opt.rules_dir = "tests/data/input/rules";
  t = dq("{" BRIDGE ",'speeds':[1],'vehicle':{'model':'library','id':'broken'}}");
  bd_error_init(&err);
  st = bd_input_parse_opts(t, "test.json", &opt, &model, &err);
  free(t);
  bd_test_int(st, BD_ERR_INPUT, "broken library vehicle: status");
  bd_test_contains(err.file, "tests/data/input/rules/vehicles/broken.json",
                   "broken library vehicle: file '%s'", err.file);
  bd_test_contains(err.where, "$.axles[1].tyre.stiffness", "broken library vehicle: where '%s'",
                   err.where);
  bd_test_contains(err.message, "must be > 0 N/m, got -5 N/m",
                   "broken library vehicle: message '%s'", err.message);
  t = dq("{" BRIDGE ",'speeds':[1],'vehicle':{'model':'library','id':'truck5-40t'}}");
  bd_error_init(&err);
  st = bd_input_parse_opts(t, "test.json", &opt, &model, &err);
  free(t);
  bd_test_int(st, BD_ERR_INPUT, "override dir without the id: status");
  bd_test_contains(err.message, "; available: broken)", "override dir: ids listed '%s'",
                   err.message);
}

static void test_traffic(void) {
  if (!ok("'lanes':{'count':2},'vehicles':[{'model':'sprung_mass','mass':'100 kN',"
          "'frequency':3,'start':'-10 m','initial_bounce':-0.1},"
          "{'axles':[{'load':'50 kN'}],'lane':1,'headway':'25 m','speed':'72 km/h'},"
          "{'axles':[{'load':'60 kN'}],'lane':1,'start':'40 m','direction':'backward',"
          "'braking':{'start':'10 m','ratio':0.5,'rise_time':'0.3 s'}}]",
          "three vehicles"))
    return;
  const bd_vehicle_entry *v = model.vehicles;
  bd_test_int((long)model.n_vehicles, 3, "traffic: 3 vehicles");
  bd_test_rel(v[0].start_x, -10.0, tol, "traffic: start");
  bd_test_rel(v[0].initial_bounce, -0.1, tol, "traffic: initial bounce");
  bd_test_int((long)v[1].lane, 1, "traffic: lane 1");
  bd_test_int(v[1].has_start, 0, "traffic: headway, no start");
  bd_test_rel(v[1].headway, 25.0, tol, "traffic: headway 25 m");
  bd_test_int(v[1].has_speed, 1, "traffic: own speed");
  bd_test_rel(v[1].speed, 20.0, tol, "traffic: 72 km/h = 20 m/s");
  bd_test_int(v[2].direction, -1, "traffic: backward = -1");
  bd_test_int(v[2].braking, 1, "traffic: braking");
  bd_test_rel(v[2].brake_x, 10.0, tol, "traffic: brake start");
  bd_test_rel(v[2].brake_ratio, 0.5, tol, "traffic: brake ratio");
  bd_test_rel(v[2].brake_rise_time, 0.3, tol, "traffic: rise time");
  bd_test_rel(model.vehicle.load[0], 1e5, 1e-12, "traffic: bd_model.vehicle is the first");
  bd_test_rel(v[0].vehicle.body[0].mass, 1e5 / g, tol, "traffic: 100 kN weight / g");
  bd_test(!bd_model_is_moving_force(&model), "traffic: not moving force");
  ok("'vehicle':{'axles':[{'load':1}],'braking':{'start':0}}", "braking defaults");
  bd_test_rel(model.vehicles[0].brake_ratio, 0.6, 0, "braking: default ratio 0.6");
  bd_test(!bd_model_is_moving_force(&model), "braking: not moving force");
}

static void test_vehicle_errors(void) {
  bad("'vehicle':" FORCES ",'vehicles':[" FORCES "]", "$.vehicles", "not both",
      "vehicle and vehicles");
  bad("'vehicles':[]", "$.vehicles", "with 1 to 4 elements, got 0", "no vehicles");
  bad("'vehicles':[" FORCES "," FORCES "," FORCES "," FORCES "," FORCES "]", "$.vehicles",
      "with 1 to 4 elements, got 5", "five vehicles");
  bad("'vehicles':[{'axles':[{'load':1}],'headway':'20 m'}]", "$.vehicles[0].headway",
      "only a vehicle after the first", "headway on the first vehicle");
  bad("'vehicles':[" FORCES ",{'axles':[{'load':1}],'headway':'20 m','start':0}]",
      "$.vehicles[1].headway", "not both", "headway and start");
  bad("'vehicles':[" FORCES ",{'axles':[{'load':1}],'headway':'-2 m'}]",
      "$.vehicles[1].headway", "must be > 0 m, got -2 m", "negative headway");
  bad("'vehicles':[" FORCES ",{'axles':[{'load':1}],'headway':'5 m','direction':'backward'}]",
      "$.vehicles[1].headway", "same direction", "headway behind an oncoming vehicle");
  bad("'vehicle':{'axles':[{'load':1}],'lane':1}", "$.vehicle.lane",
      "must be < lanes.count = 1", "lane >= lanes.count");
  bad("'lanes':{'count':2},'vehicles':[{'axles':[{'load':1}],'lane':2}]", "$.vehicles[0].lane",
      "must be < lanes.count = 2 (lanes are numbered from 0), got 2", "lane 2 of 2");
  bad("'vehicle':{'axles':[{'load':1}],'lane':-1}", "$.vehicle.lane", "got -1", "lane -1");
  bad("'vehicle':{'axles':[{'load':1}],'speed':'-3 m/s'}", "$.vehicle.speed",
      "must be > 0 m/s, got -3 m/s", "negative own speed");
  bad("'vehicle':{'axles':[{'load':1}],'direction':'reverse'}", "$.vehicle.direction",
      "expected one of: forward, backward", "bad direction");
  bad("'vehicle':{'axles':[{'load':1}],'start':'5 kg'}", "$.vehicle.start", "kg",
      "start not a length");
  bad("'vehicle':{'axles':[{'load':1}],'start':'5 m'}", "$.vehicle.start",
      "must leave every axle off the bridge at t = 0: <= 0 m travelling forward, >= 20 m "
      "(the bridge length) backward, got 5 m",
      "forward start on the bridge");
  bad("'vehicles':[{'axles':[{'load':1}],'start':'19 m','direction':'backward'}]",
      "$.vehicles[0].start", "got 19 m", "backward start on the bridge");
  bad("'vehicle':{'axles':[{'load':1}],'start':'-50 m'},'road':{'class':'A','approach':'40 m'}",
      "$.vehicle.start", "the front axle starts at -50 m, off the road (from -40 m to 40 m)",
      "start before the road table");
  bad("'vehicles':[{'axles':[{'load':1}],'start':'-30 m'},{'axles':[{'load':1}],"
      "'headway':'20 m'}],'road':{'features':[{'type':'ramp','height':0.01}],'approach':'40 m'}",
      "$.vehicles[1].headway", "the front axle starts at -50 m", "headway before the road table");
  /* one start rule (bd_model_start): a backward vehicle without "start" starts at L + exit =
   * 40 m, on the road (it was refused at L + approach = 120 m) */
  ok("'vehicles':[{'axles':[{'load':1}],'direction':'backward'}],'road':{'class':'A'}",
     "backward default start at L + exit, on the road");
  bad("'vehicles':[{'axles':[{'load':1}],'direction':'backward','start':'50 m'}],"
      "'road':{'class':'A'}",
      "$.vehicles[0].start", "the front axle starts at 50 m, off the road (from -100 m to 40 m)",
      "backward start beyond the exit");
  bad("'vehicle':{'model':'library','id':'truck5-40t'},'road':{'class':'A','exit':'10 m'}",
      "$.road.exit", "must be >= the length of vehicle 0, 12.5 m", "exit shorter than the truck");
  bad("'vehicle':{'axles':[{'load':1}],'initial_bounce':0.1}", "$.vehicle.initial_bounce",
      "needs a vehicle with a sprung body (model \"forces\" has none), got 0.1",
      "initial bounce of constant forces");
  bad("'vehicle':{'axles':[{'load':1}],'braking':{'ratio':0.5}}", "$.vehicle.braking",
      "missing required key 'start'", "braking without start");
  bad("'vehicle':{'axles':[{'load':1}],'braking':{'start':0,'ratio':1.5}}",
      "$.vehicle.braking.ratio", "must be in (0, 1], got 1.5", "braking ratio 1.5");
  bad("'vehicle':{'axles':[{'load':1}],'braking':{'start':0,'rise_time':'-1 s'}}",
      "$.vehicle.braking.rise_time", "must be >= 0 s, got -1 s", "negative rise time");
  bad("'vehicle':{'axles':[{'load':1}],'braking':{'start':0,'rate':1}}",
      "$.vehicle.braking.rate", "did you mean 'ratio'?", "braking unknown key");
  bad("'vehicle':{'axles':[{'load':1}],'mass':1}", "$.vehicle.mass", "unknown key 'mass'",
      "forces with a sprung-mass key");
  bad("'vehicle':{'model':'sprung_mass','mass':'-120 kip','frequency':'2 Hz'}",
      "$.vehicle.mass", "must be > 0 kg, got -54431.0844 kg (\"-120 kip\")",
      "negative sprung weight (checked as the mass it is, as in every mass slot)");
  bad("'vehicle':{'model':'sprung_mass','mass':'1 m','frequency':'2 Hz'}", "$.vehicle.mass",
      "unit 'm' is not a mass or a weight (expected kg, t, lb or N, kN, kip, lbf), got \"1 m\"",
      "sprung mass in metres");
  bad("'vehicle':{'model':'sprung_mass','mass':'abc kg','frequency':'2 Hz'}", "$.vehicle.mass",
      "abc", "sprung mass unparsable");
  bad("'vehicle':{'model':'sprung_mass','mass':1000,'frequency':'0 Hz'}",
      "$.vehicle.frequency", "must be > 0 Hz, got 0 Hz", "zero frequency");
  bad("'vehicle':{'model':'sprung_mass','mass':1000,'frequency':2,'damping_ratio':1}",
      "$.vehicle.damping_ratio", "must be in [0, 1), got 1", "critical damping");
  bad("'vehicle':{'model':'quarter_car','sprung_mass':1000,'suspension_stiffness':'-1 N/m'}",
      "$.vehicle.suspension_stiffness", "must be > 0 N/m, got -1 N/m", "negative k_s");
  bad("'vehicle':{'model':'quarter_car','sprung_mass':1000,'suspension_stiffness':1,"
      "'tyre_damping':'-2 N*s/m'}",
      "$.vehicle.tyre_damping", "must be >= 0 N.s/m, got -2 N.s/m", "negative c_t");
  bad("'vehicle':{'model':'two_axle','mass':1000,'frequency':2,'axle_spacing':'4 m',"
      "'a1':1,'pitch_index':1}",
      "$.vehicle.a1", "must be in (0, 1), got 1", "a1 = 1");
  bad("'vehicle':{'model':'two_axle','mass':1000,'frequency':2,'axle_spacing':'4 m'}",
      "$.vehicle", "missing required key 'pitch_index'", "two axle without pitch index");
  bad("'vehicle':{'model':'two_axle','mass':1000,'frequency':2,'axle_spacing':'0 m',"
      "'pitch_index':1}",
      "$.vehicle.axle_spacing", "must be > 0 m, got 0 m", "zero spacing");
  bad("'vehicle':{'model':'library','id':'truck9'}", "$.vehicle.id",
      "unknown library vehicle \"truck9\"", "unknown library id");
  bad("'vehicle':{'model':'library','id':'truck9'}", "$.vehicle.id",
      "h20-s16-axle-hrb1959, hs20-44-gupta1980, truck5-38t, truck5-40t",
      "unknown library id lists the ids");
  bad("'vehicle':{'model':'library','id':'../codes/en1991-2'}", "$.vehicle.id",
      "is not a library vehicle id", "library id with a path");
  bad("'vehicle':{'model':'library'}", "$.vehicle", "missing required key 'id'",
      "library without id");
  bad("'vehicle':{'model':'library','id':7}", "$.vehicle.id", "expected a string",
      "library id a number");
  bad("'vehicle':{'model':'general','bodies':[{'mass':'1 t','x_cg':0}],'axles':[{'x':0,"
      "'suspension':{'stiffness':'1 kN/m'},'tyre':{'stiffness':'-5 N/m'}}]}",
      "$.vehicle.axles[0].tyre.stiffness", "must be > 0 N/m, got -5 N/m",
      "general: the reader refuses it at its own path");
  bad("'vehicle':{'model':'general','bodies':[{'mass':'1 t','x_cg':0}],'axles':[{'x':0,"
      "'body':1,'suspension':{'stiffness':'1 kN/m'},'tyre':{'rigid':true}}]}",
      "$.vehicle.axles[0].body", "integer in [0, 1), got 1", "general: bad body index");
  bad("'vehicle':{'model':'general','bodies':[{'mass':'1 t','x_cg':0}],'axles':[{'x':0,"
      "'suspension':{'stiffness':'1 kN/m'}}]}",
      "$.vehicle.axles[0]", "missing required key 'tyre'", "general: no tyre");
  bad("'vehicle':{'model':'general','bodies':[{'mass':'1 t','x_cg':1}],'axles':[{'x':0,"
      "'suspension':{'stiffness':'1 kN/m'},'tyre':{'rigid':true},'static_load':'5 kN'},"
      "{'x':2,'suspension':{'stiffness':'1 kN/m'},'tyre':{'rigid':true}}]}",
      "$.vehicle.axles", "on every axle or on none, got 1 of 2", "general: some static loads");
  /* "bodies": [] is a set of constant forces (the EN 1991-2 fatigue vehicles): the axles
   * are still required */
  bad("'vehicle':{'model':'general','bodies':[],'axles':[]}", "$.vehicle.axles",
      "expected an array of 1 to 10 objects, got 0", "general: no bodies, no axles");
  bad("'vehicle':{'model':'general','axles':[{'x':0,'static_load':'1 kN'}]}", "$.vehicle",
      "missing required key 'bodies'", "general: bodies not given");
}

/* ---- road ---- */

static void test_road(void) {
  if (ok("'vehicle':" FORCES ",'road':{'class':'B'}", "road class B")) {
    bd_test_int(model.road.given, 1, "road: given");
    bd_test_int(model.road.params.iso_class, 'B', "road: class B");
    bd_test_int((long)model.road.n_profiles, 10, "road: 10 profiles by default with a class");
    bd_test_int((long)model.road.params.seed, 1, "road: seed default 1");
    bd_test_rel(model.road.params.tyre_patch, 0.24, 0, "road: patch default 0.24 m");
    bd_test_rel(model.road.params.approach_length, 100.0, 0, "road: approach default 100 m");
    bd_test_rel(model.road.params.exit_length, 20.0, 0, "road: exit default 20 m");
    bd_test(!bd_model_is_moving_force(&model), "road class: not moving force");
    bd_road_params p = bd_model_road_params(&model);
    bd_test_rel(p.bridge_length, 20.0, tol, "road params: bridge length set");
    bd_test(p.features == NULL && p.measured_x == NULL, "road params: no arrays");
  }
  if (ok("'vehicle':" FORCES ",'road':{'gd_n0':'64e-6 m^3','waviness':2.5,'n_min':0.05,"
         "'n_max':'2 1/m','harmonics':500,'profiles':3,'seed':42,'tyre_patch':'0.3 m',"
         "'approach':'50 m','exit':'30 m','dx':'0.02 m'}",
         "road every key")) {
    const bd_road_params *p = &model.road.params;
    bd_test_int(p->iso_class, 0, "road: no class");
    bd_test_rel(p->gd_n0, 64e-6, tol, "road: gd_n0");
    bd_test_rel(p->waviness, 2.5, tol, "road: waviness");
    bd_test_rel(p->n_min, 0.05, tol, "road: n_min");
    bd_test_rel(p->n_max, 2.0, tol, "road: n_max");
    bd_test_int((long)p->n_harmonics, 500, "road: harmonics");
    bd_test_int((long)model.road.n_profiles, 3, "road: profiles");
    bd_test_int((long)p->seed, 42, "road: seed");
    bd_test_rel(p->tyre_patch, 0.3, tol, "road: tyre patch");
    bd_test_rel(p->approach_length, 50.0, tol, "road: approach");
    bd_test_rel(p->exit_length, 30.0, tol, "road: exit");
    bd_test_rel(p->dx, 0.02, tol, "road: dx");
  }
  if (ok("'vehicle':" FORCES ",'road':{'tyre_patch':0.2,'approach':'10 m'}", "smooth road")) {
    bd_test_int((long)model.road.n_profiles, 1, "smooth road: 1 profile");
    bd_test(bd_model_is_moving_force(&model), "smooth road given: still moving force");
  }
  if (ok("'vehicle':" FORCES ",'road':{'features':[{'type':'bump','position':'-20 m',"
         "'height':'25 mm','length':'3 m'},{'type':'ramp','height':'27.43 mm'},"
         "{'type':'ramp','height':'-1 in','position':'21 m'},"
         "{'type':'plank','position':'10 m'},{'type':'plank','position':'12 m',"
         "'wheel_radius':'0.5 m'},{'type':'gap','position':'-0.05 m','depth':'10 mm',"
         "'width':'50 mm'}]}",
         "features")) {
    const bd_road_feature *f = model.road.feature;
    bd_test_int((long)model.road.n_features, 6, "features: 6");
    bd_test_int(f[0].kind, BD_ROAD_BUMP, "bump kind");
    bd_test_rel(f[0].position, -20.0, tol, "bump position");
    bd_test_rel(f[0].height, 0.025, tol, "bump height");
    bd_test_rel(f[0].length, 3.0, tol, "bump length");
    bd_test_int(f[1].kind, BD_ROAD_RAMP, "ramp kind");
    bd_test_abs(f[1].position, 0.0, 0, "ramp top at the entry by default");
    bd_test_rel(f[1].length, 0.02743, tol, "ramp 45 degrees: run = height");
    bd_test_rel(f[2].height, -0.0254, tol, "ramp down 1 in");
    bd_test_int(f[3].kind, BD_ROAD_PLANK, "plank kind");
    bd_test_rel(f[3].height, 0.0254, tol, "plank 1 in high");
    bd_test_int(f[4].kind, BD_ROAD_BUMP, "plank with wheel: hub path bump");
    double d = sqrt(2 * 0.5 * 0.0254 - 0.0254 * 0.0254);
    bd_test_rel(f[4].position, 12.0 - d, 1e-12, "plank hub: starts d before the board");
    bd_test_int(f[5].kind, BD_ROAD_GAP, "gap kind");
    bd_test_rel(f[5].height, 0.01, tol, "gap depth");
    bd_test_rel(f[5].length, 0.05, tol, "gap width");
    bd_test(!bd_model_is_moving_force(&model), "features: not moving force");
    bd_road_params p = bd_model_road_params(&model);
    bd_test(p.features == model.road.feature && p.n_features == 6, "road params: features");
  }
  bd_error err;
  if (parse_in("'vehicle':" FORCES ",'road':{'measured':'profile-mm.csv'}",
               "tests/data/input/x.json", &err) == BD_OK) {
    bd_test_int((long)model.road.n_measured, 2, "measured mm: 2 points");
    bd_test_rel(model.road.measured_x[0], -1.0, tol, "measured mm: x");
    bd_test_rel(model.road.measured_r[0], 2.5e-3, tol, "measured mm: r in mm -> m");
    bd_test_contains(model.road.measured_file, "profile-mm.csv", "measured: file kept");
    bd_road_params p = bd_model_road_params(&model);
    bd_test(p.measured_x == model.road.measured_x && p.n_measured == 2, "road params: measured");
  } else {
    bd_test(0, "measured mm parses (%s)", err.message);
  }
  if (parse_in("'vehicle':" FORCES ",'road':{'measured':'profile-ok.csv'}",
               "tests/data/input/x.json", &err) == BD_OK) {
    bd_test_int((long)model.road.n_measured, 3, "measured m: 3 points");
    bd_test_rel(model.road.measured_r[2], -0.002, tol, "measured m: r");
  } else {
    bd_test(0, "measured m parses (%s)", err.message);
  }
}

static void test_road_errors(void) {
  bad("'vehicle':" FORCES ",'road':{'class':'J'}", "$.road.class",
      "expected an ISO 8608 class \"A\" to \"H\", got the string \"J\"", "class J");
  bad("'vehicle':" FORCES ",'road':{'class':'A','gd_n0':1e-5}", "$.road.gd_n0", "not both",
      "class and gd_n0");
  bad("'vehicle':" FORCES ",'road':{'gd_n0':'-1e-6 m^3'}", "$.road.gd_n0",
      "must be > 0 m^3, got -1e-06 m^3", "negative gd_n0");
  bad("'vehicle':" FORCES ",'road':{'class':'A','n_min':1,'n_max':0.5}", "$.road.n_max",
      "n_max must be > n_min = 1 cycle/m, got 0.5 cycle/m", "n_max < n_min");
  bad("'vehicle':" FORCES ",'road':{'class':'A','n_max':8}", "$.road.n_max",
      "<= 1/(4 dx) = 5 cycle/m", "n_max above the grid");
  bad("'vehicle':" FORCES ",'road':{'tyre_patch':'0.1 m'}", "$.road.tyre_patch",
      "dx must be <= tyre_patch / 4 = 0.025 m, got dx = 0.05 m", "patch too short for dx");
  bad("'vehicle':" FORCES ",'road':{'dx':'0.1 m'}", "$.road.dx",
      "dx must be <= tyre_patch / 4 = 0.06 m, got dx = 0.1 m", "dx too coarse");
  bad("'vehicle':" FORCES ",'road':{'profiles':0}", "$.road.profiles",
      "integer in [1, 1000], got 0", "profiles 0");
  bad("'vehicle':" FORCES ",'road':{'profiles':1001}", "$.road.profiles",
      "integer in [1, 1000], got 1001", "profiles 1001");
  bad("'vehicle':" FORCES ",'road':{'seed':-1}", "$.road.seed", "got -1", "negative seed");
  bad("'vehicle':" FORCES ",'road':{'seed':1.5}", "$.road.seed", "expected an integer",
      "fractional seed");
  bad("'vehicle':" FORCES ",'road':{'approach':'-5 m'}", "$.road.approach",
      "must be >= 0 m, got -5 m", "negative approach");
  bad("'vehicle':" FORCES ",'road':{'dx':0}", "$.road.dx", "must be > 0 m, got 0 m", "dx 0");
  bad("'vehicle':" FORCES ",'road':{'features':[{'position':0}]}", "$.road.features[0]",
      "missing required key 'type'", "feature without type");
  bad("'vehicle':" FORCES ",'road':{'features':[{'type':'pothole'}]}",
      "$.road.features[0].type", "expected one of: bump, ramp, plank, gap", "unknown feature");
  bad("'vehicle':" FORCES ",'road':{'features':[{'type':'bump','position':0,'height':0,"
      "'length':1}]}",
      "$.road.features[0].height", "must be != 0 m", "bump height 0");
  bad("'vehicle':" FORCES ",'road':{'features':[{'type':'bump','position':0,'height':0.01,"
      "'length':'-1 m'}]}",
      "$.road.features[0].length", "must be > 0 m, got -1 m", "bump negative length");
  bad("'vehicle':" FORCES ",'road':{'features':[{'type':'ramp','height':'0 mm'}]}",
      "$.road.features[0].height", "must be != 0 m", "ramp height 0");
  bad("'vehicle':" FORCES ",'road':{'features':[{'type':'ramp','height':0.01,'length':1}]}",
      "$.road.features[0].length", "unknown key 'length'", "ramp length not a key");
  bad("'vehicle':" FORCES ",'road':{'features':[{'type':'plank','position':0,"
      "'wheel_radius':'0.5 in'}]}",
      "$.road.features[0].wheel_radius", "must be > 0.0254 m, got 0.0127 m", "small wheel");
  bad("'vehicle':" FORCES ",'road':{'features':[{'type':'gap','position':0,'depth':0,"
      "'width':0.05}]}",
      "$.road.features[0].depth", "must be > 0 m, got 0 m", "gap depth 0");
  bad("'vehicle':" FORCES ",'road':{'features':[{'type':'gap','position':0,'depth':0.01}]}",
      "$.road.features[0]", "missing required key 'width'", "gap without width");
  bad("'vehicle':" FORCES ",'road':{'features':{}}", "$.road.features",
      "expected an array of features", "features an object");
  bad_named("'vehicle':" FORCES ",'road':{'measured':'profile-bad.csv'}",
            "tests/data/input/x.json", "$.road.measured",
            "tests/data/input/profile-bad.csv:3: expected two numbers \"x,r\", got \"0.5,abc\"",
            "bad CSV line");
  bad_named("'vehicle':" FORCES ",'road':{'measured':'profile-decreasing.csv'}",
            "tests/data/input/x.json", "$.road.measured",
            "profile-decreasing.csv:4: x must be strictly increasing, got 0.5 m after 0.5 m",
            "CSV x not increasing");
  bad_named("'vehicle':" FORCES ",'road':{'measured':'profile-header.csv'}",
            "tests/data/input/x.json", "$.road.measured",
            "profile-header.csv:1: expected the header \"x_m,r_m\" or \"x_m,r_mm\", got \"x,r\"",
            "CSV header without units");
  bad_named("'vehicle':" FORCES ",'road':{'measured':'profile-long.csv'}",
            "tests/data/input/x.json", "$.road.measured",
            "profile-long.csv:3: line longer than 510 characters", "CSV line too long");
  { /* a profile that cannot be read is a file error (exit 4), README's table */
    bd_error err;
    bd_status st = parse_in("'vehicle':" FORCES ",'road':{'measured':'nothing.csv'}",
                            "tests/data/input/x.json", &err);
    bd_test_int(st, BD_ERR_IO, "CSV missing: status");
    bd_test_contains(err.where, "$.road.measured", "CSV missing: where '%s'", err.where);
    bd_test_contains(err.message, "tests/data/input/nothing.csv: cannot open the road profile: ",
                     "CSV missing: message '%s'", err.message);
  }
  bad("'vehicle':" FORCES ",'road':{'measured':3}", "$.road.measured",
      "expected the name of a CSV file", "measured a number");
}

/* ---- analysis additions ---- */

static void test_analysis(void) {
  if (ok("'vehicle':" FORCES, "analysis defaults")) {
    bd_test_rel(model.analysis.vehicle_mode_fraction, 0.05, 0, "default vehicle mode fraction");
    bd_test_int(model.analysis.convergence_check, 1, "default convergence check on");
    bd_test_rel(model.analysis.characteristic_k, 2.0, 0, "default k = 2");
    bd_test_rel(model.analysis.confidence, 0.95, 0, "default confidence 0.95");
    bd_test_int((long)model.road.n_profiles, 1, "default 1 profile");
    bd_test_int(model.road.given, 0, "no road");
  }
  if (ok("'vehicle':" FORCES ",'analysis':{'vehicle_mode_fraction':0.02,"
         "'convergence_check':false,'characteristic_k':1.645,'confidence':0.9}",
         "analysis additions")) {
    bd_test_rel(model.analysis.vehicle_mode_fraction, 0.02, tol, "vehicle mode fraction");
    bd_test_int(model.analysis.convergence_check, 0, "convergence check off");
    bd_test_rel(model.analysis.characteristic_k, 1.645, tol, "characteristic k");
    bd_test_rel(model.analysis.confidence, 0.9, tol, "confidence");
  }
  bad("'vehicle':" FORCES ",'analysis':{'confidence':1}", "$.analysis.confidence",
      "must be in (0, 1), got 1", "confidence 1");
  bad("'vehicle':" FORCES ",'analysis':{'convergence_check':1}", "$.analysis.convergence_check",
      "expected true or false, got the number 1", "convergence check a number");
  bad("'vehicle':" FORCES ",'analysis':{'characteristic_k':-1}", "$.analysis.characteristic_k",
      "must be >= 0, got -1", "negative k");
  bad("'vehicle':" FORCES ",'analysis':{'vehicle_mode_fraction':0}",
      "$.analysis.vehicle_mode_fraction", "must be in (0, 1], got 0", "vehicle fraction 0");
}

int main(void) {
  test_library_files();
  test_library_errors();
  test_examples();
  test_forces();
  test_sprung_mass();
  test_quarter_car();
  test_two_axle();
  test_library_and_general();
  test_traffic();
  test_vehicle_errors();
  test_road();
  test_road_errors();
  test_analysis();
  return bd_test_summary();
}
