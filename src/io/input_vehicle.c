/* input_vehicle.c - one vehicle entry of the input file: the common keys
 * (direction, start, braking, transverse position), then one parse function
 * per model, the entries of vehicle_models (forces, sprung_mass, quarter_car,
 * two_axle, library, general; the general layout is vehicle_io.c's).
 *
 * Ref: [HumarKashif1993] eq. (5), (6), (9), (14); [GuptaTraillNash1980]
 * braking.  Each entry gets a bd_vehicle checked with bd_vehicle_check at its
 * JSON path.  A weight given where a vehicle mass is expected ("120 kip") is
 * divided by standard gravity g = 9.80665 m/s^2 (the mass/weight rule of
 * units.h, applied by bd_in_quantity as in every mass slot). */
#define _POSIX_C_SOURCE 200809L /* opendir: listing the vehicle library */
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridgedyn/fileio.h"
#include "input_internal.h"
#include "vehicle_io_impl.h"

/* A_v: above 1 the wheels leave the road (warned); beyond 100 it is no bounce */
static const bd_range range_bounce = {-100.0, 100.0, 0, 0};

/* A mass, or a weight divided by standard gravity (a sprung weight of "120
 * kip" is a mass of 533.8 kN / g = 54431 kg): a quantity in kg, which takes
 * a weight by the mass/weight rule (bd_in_quantity, units.h). */
static bd_status mass_or_weight(bd_in *in, const cJSON *obj, const char *path,
                                const char *key, int required, bd_range r, double *out) {
  if (required && !bd_in_member(obj, key))
    return bd_in_missing(in, path, key, "a mass (kg, lb) or a weight (kN, kip)");
  return bd_in_opt_quantity(in, obj, path, key, "kg", r, out);
}

/* Axle i; the offset of the first axle defaults to 0 (it is usually the
 * front axle), every other axle must give its offset. */
static bd_status parse_axle(bd_in *in, const cJSON *j, const char *path, size_t i,
                            double *load, double *offset) {
  bd_status st = bd_in_expect_object(in, j, path, bd_in_keys_axle);
  if (st == BD_OK) st = bd_in_req_quantity(in, j, path, "load", "N", bd_in_range_positive, load);
  *offset = 0.0;
  if (st == BD_OK && i > 0 && !bd_in_member(j, "offset")) {
    return bd_in_missing(in, path, "offset", "distance behind the front axle, e.g. \"4.3 m\"");
  }
  if (st == BD_OK) st = bd_in_opt_quantity(in, j, path, "offset", "m", bd_in_range_nonneg, offset);
  return st;
}

/* Constant axle forces.  The entry's bd_vehicle is the same forces
 * (bd_vehicle_forces) when they fit BD_VEHICLE_MAX_AXLES; a longer force
 * train is only usable by the moving-force solver (checked in
 * check_traffic). */
static bd_status parse_vehicle_forces(bd_in *in, const cJSON *j, const char *path,
                                      bd_vehicle_entry *e, bd_force_vehicle *fv) {
  const cJSON *axles = bd_in_member(j, "axles");
  if (!axles) return bd_in_missing(in, path, "axles", "a list of {\"load\", \"offset\"}");
  bd_path ap;
  bd_in_path_key(ap, path, "axles");
  size_t n = 0;
  bd_status st = bd_in_array_of(in, axles, ap, "an array of axles", 1, BD_MAX_AXLES, &n);
  for (size_t i = 0; st == BD_OK && i < n; ++i) {
    bd_path p;
    bd_in_path_index(p, ap, i);
    st = parse_axle(in, cJSON_GetArrayItem(axles, (int)i), p, i, &fv->load[i], &fv->offset[i]);
  }
  fv->n_axles = n;
  if (st != BD_OK || n > BD_VEHICLE_MAX_AXLES) return st;
  st = bd_vehicle_forces(fv->load, fv->offset, n, &e->vehicle, in->err);
  if (st == BD_OK) st = bd_vehicle_check(&e->vehicle, path, in->err);
  return st;
}

/* Ref: [HumarKashif1993] eq. (6): one sprung mass on a massless axle. */
static bd_status parse_vehicle_sprung_mass(bd_in *in, const cJSON *j, const char *path,
                                           bd_vehicle_entry *e, bd_force_vehicle *fv) {
  (void)fv;
  double mass = 0.0, f = 0.0, zeta = 0.0;
  bd_status st = mass_or_weight(in, j, path, "mass", 1, bd_in_range_positive, &mass);
  if (st == BD_OK)
    st = bd_in_req_quantity(in, j, path, "frequency", "Hz", bd_in_range_positive, &f);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "damping_ratio", "1", bd_in_range_damping, &zeta);
  if (st == BD_OK) st = bd_vehicle_sprung_mass(mass, f, zeta, &e->vehicle, in->err);
  if (st == BD_OK) st = bd_vehicle_check(&e->vehicle, path, in->err);
  return st;
}

/* Ref: [HumarKashif1993] eq. (5): sprung and unsprung mass. */
static bd_status parse_vehicle_quarter_car(bd_in *in, const cJSON *j, const char *path,
                                           bd_vehicle_entry *e, bd_force_vehicle *fv) {
  (void)fv;
  double ms = 0.0, mu = 0.0, ks = 0.0, cs = 0.0, kt = 0.0, ct = 0.0;
  bd_status st = mass_or_weight(in, j, path, "sprung_mass", 1, bd_in_range_positive, &ms);
  if (st == BD_OK) st = mass_or_weight(in, j, path, "unsprung_mass", 0, bd_in_range_nonneg, &mu);
  if (st == BD_OK)
    st = bd_in_req_quantity(in, j, path, "suspension_stiffness", "N/m", bd_in_range_positive, &ks);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "suspension_damping", "N.s/m", bd_in_range_nonneg, &cs);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "tyre_stiffness", "N/m", bd_in_range_nonneg, &kt);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "tyre_damping", "N.s/m", bd_in_range_nonneg, &ct);
  if (st == BD_OK) st = bd_vehicle_quarter_car(ms, mu, ks, cs, kt, ct, &e->vehicle, in->err);
  if (st == BD_OK) st = bd_vehicle_check(&e->vehicle, path, in->err);
  return st;
}

/* Ref: [HumarKashif1993] eq. (14): rigid body with bounce and pitch. */
static bd_status parse_vehicle_two_axle(bd_in *in, const cJSON *j, const char *path,
                                        bd_vehicle_entry *e, bd_force_vehicle *fv) {
  (void)fv;
  double mass = 0.0, f = 0.0, zeta = 0.0, S = 0.0, a1 = 0.5, pitch = 0.0;
  static const bd_range range_a1 = {0.0, 1.0, 1, 1};
  bd_status st = mass_or_weight(in, j, path, "mass", 1, bd_in_range_positive, &mass);
  if (st == BD_OK)
    st = bd_in_req_quantity(in, j, path, "frequency", "Hz", bd_in_range_positive, &f);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "damping_ratio", "1", bd_in_range_damping, &zeta);
  if (st == BD_OK)
    st = bd_in_req_quantity(in, j, path, "axle_spacing", "m", bd_in_range_positive, &S);
  if (st == BD_OK) st = bd_in_opt_quantity(in, j, path, "a1", "1", range_a1, &a1);
  if (st == BD_OK)
    st = bd_in_req_quantity(in, j, path, "pitch_index", "1", bd_in_range_positive, &pitch);
  if (st == BD_OK) st = bd_vehicle_two_axle(mass, f, zeta, S, a1, pitch, &e->vehicle, in->err);
  if (st == BD_OK) st = bd_vehicle_check(&e->vehicle, path, in->err);
  return st;
}

/* The general layout of vehicle.h written inline. */
static bd_status parse_vehicle_general(bd_in *in, const cJSON *j, const char *path,
                                       bd_vehicle_entry *e, bd_force_vehicle *fv) {
  (void)fv;
  bd_status st = bd_vio_parse_layout(j, path, in->units, &e->vehicle, in->err);
  if (st == BD_OK) st = bd_vehicle_check(&e->vehicle, path, in->err);
  return st;
}

/* A library id is a file name: letters, digits, '-', '_', '.', not leading '.'
 * (no path separators, so it cannot leave the library directory). */
int bd_in_library_id_ok(const char *id) {
  if (!id[0] || id[0] == '.' || strlen(id) >= 64) return 0;
  for (const char *c = id; *c; ++c) {
    if (!isalnum((unsigned char)*c) && *c != '-' && *c != '_' && *c != '.') return 0;
  }
  return 1;
}

static int compare_names(const void *a, const void *b) {
  return strcmp((const char *)a, (const char *)b);
}

/* "a, b, c": the ids of DIR/vehicles/ *.json, sorted. */
static void library_ids(const char *dir, char *buf, size_t size) {
  char names[64][64];
  size_t n = 0;
  char vdir[1100];
  snprintf(vdir, sizeof vdir, "%s/vehicles", dir);
  DIR *d = opendir(vdir);
  buf[0] = '\0';
  if (!d) {
    snprintf(buf, size, "none: cannot open %.200s", vdir);
    return;
  }
  for (struct dirent *de; (de = readdir(d)) && n < 64;) {
    size_t len = strlen(de->d_name);
    if (len > 5 && len < 64 + 5 && strcmp(de->d_name + len - 5, ".json") == 0) {
      snprintf(names[n], sizeof names[n], "%.*s", (int)(len - 5), de->d_name);
      ++n;
    }
  }
  closedir(d);
  qsort(names, n, sizeof names[0], compare_names);
  size_t o = 0;
  for (size_t i = 0; i < n && o + 1 < size; ++i) {
    int w = snprintf(buf + o, size - o, "%s%s", i ? ", " : "", names[i]);
    if (w < 0) break;
    o += (size_t)w;
  }
  if (n == 0) snprintf(buf, size, "none in %.200s", vdir);
}

/* rules/vehicles/<id>.json; its errors name that file and its JSON path. */
static bd_status parse_vehicle_library(bd_in *in, const cJSON *j, const char *path,
                                       bd_vehicle_entry *e, bd_force_vehicle *fv) {
  (void)fv;
  bd_path p;
  bd_in_path_key(p, path, "id");
  const cJSON *id = bd_in_member(j, "id");
  if (!id) return bd_in_missing(in, path, "id", "the name of a file rules/vehicles/<id>.json");
  if (!cJSON_IsString(id)) return bd_in_type_error(in, p, "a string", id);
  char avail[600];
  if (!bd_in_library_id_ok(id->valuestring)) {
    library_ids(in->rules_dir, avail, sizeof avail);
    return bd_in_error(in, p,
                       "\"%.80s\" is not a library vehicle id (letters, digits, '-', '_', "
                       "'.'; available: %s)",
                       id->valuestring, avail);
  }
  snprintf(e->library_id, sizeof e->library_id, "%s", id->valuestring);
  char file[1200];
  snprintf(file, sizeof file, "%s/vehicles/%s.json", in->rules_dir, id->valuestring);
  if (bd_file_check_regular(file) == ENOENT) {
    library_ids(in->rules_dir, avail, sizeof avail);
    return bd_in_error(in, p, "unknown library vehicle \"%s\" (no file %s; available: %s)",
                       id->valuestring, file, avail);
  }
  char name[BD_TEXT_MAX] = "";
  bd_status st = bd_vio_load_file(file, in->units, &e->vehicle, name, sizeof name, in->err);
  if (st == BD_OK && !e->name[0]) snprintf(e->name, sizeof e->name, "%s", name);
  return st;
}

typedef bd_status (*bd_vehicle_parser)(bd_in *, const cJSON *, const char *,
                                       bd_vehicle_entry *, bd_force_vehicle *);

/* The vehicle models, in bd_vehicle_model order. */
static const struct {
  const char *model;
  bd_vehicle_model kind;
  const char *const *keys;
  bd_vehicle_parser parse;
} vehicle_models[] = {
    {"forces", BD_VMODEL_FORCES, bd_in_keys_vehicle_forces, parse_vehicle_forces},
    {"sprung_mass", BD_VMODEL_SPRUNG_MASS, bd_in_keys_vehicle_sprung_mass, parse_vehicle_sprung_mass},
    {"quarter_car", BD_VMODEL_QUARTER_CAR, bd_in_keys_vehicle_quarter_car, parse_vehicle_quarter_car},
    {"two_axle", BD_VMODEL_TWO_AXLE, bd_in_keys_vehicle_two_axle, parse_vehicle_two_axle},
    {"library", BD_VMODEL_LIBRARY, bd_in_keys_vehicle_library, parse_vehicle_library},
    {"general", BD_VMODEL_GENERAL, bd_in_keys_vehicle_general, parse_vehicle_general},
};
static const char *const vehicle_model_names[] = {"forces",   "sprung_mass", "quarter_car",
                                                  "two_axle", "library",     "general",
                                                  NULL};
_Static_assert(sizeof vehicle_model_names / sizeof vehicle_model_names[0] ==
                   sizeof vehicle_models / sizeof vehicle_models[0] + 1,
               "vehicle_model_names must list vehicle_models in order");

static const char *const direction_names[] = {"forward", "backward", NULL};

static bd_status parse_braking(bd_in *in, const cJSON *veh, const char *path,
                               bd_vehicle_entry *e) {
  const cJSON *j = bd_in_member(veh, "braking");
  if (!j) return BD_OK;
  bd_path p;
  bd_in_path_key(p, path, "braking");
  static const bd_range range_ratio = {0.0, 1.0, 1, 0};
  bd_status st = bd_in_expect_object(in, j, p, bd_in_keys_braking);
  if (st == BD_OK) st = bd_in_req_quantity(in, j, p, "start", "m", bd_in_range_any, &e->brake_x);
  if (st == BD_OK) st = bd_in_opt_quantity(in, j, p, "ratio", "1", range_ratio, &e->brake_ratio);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, p, "rise_time", "s", bd_in_range_nonneg, &e->brake_rise_time);
  e->braking = st == BD_OK;
  return st;
}

/* lane, start/headway, speed, direction, initial bounce, braking. */
static bd_status parse_vehicle_common(bd_in *in, const cJSON *j, const char *path, size_t index,
                                      const bd_model *m, bd_vehicle_entry *e) {
  bd_status st = bd_in_opt_text(in, j, path, "name", e->name, sizeof e->name);
  const cJSON *lane = bd_in_member(j, "lane");
  if (st == BD_OK && lane) {
    bd_path p;
    bd_in_path_key(p, path, "lane");
    st = bd_in_opt_count(in, j, path, "lane", 0, 1000, &e->lane);
    if (st == BD_OK && e->lane >= m->lanes.n_lanes) {
      return bd_in_error(in, p, "must be < lanes.count = %zu (lanes are numbered from 0), got %zu",
                         m->lanes.n_lanes, e->lane);
    }
  }
  if (st == BD_OK && bd_in_member(j, "start")) {
    st = bd_in_opt_quantity(in, j, path, "start", "m", bd_in_range_any, &e->start_x);
    e->has_start = 1;
  }
  if (st == BD_OK && bd_in_member(j, "headway")) {
    bd_path p;
    bd_in_path_key(p, path, "headway");
    if (index == 0) {
      return bd_in_error(in, p,
                         "only a vehicle after the first may have a headway (it starts "
                         "behind the previous vehicle's front axle)");
    }
    if (e->has_start) return bd_in_error(in, p, "give \"start\" or \"headway\", not both");
    st = bd_in_opt_quantity(in, j, path, "headway", "m", bd_in_range_positive, &e->headway);
  }
  if (st == BD_OK && bd_in_member(j, "speed")) {
    st = bd_in_opt_quantity(in, j, path, "speed", "m/s", bd_in_range_positive, &e->speed);
    e->has_speed = 1;
  }
  int dir = 0;
  if (st == BD_OK) st = bd_in_opt_choice(in, j, path, "direction", direction_names, &dir);
  e->direction = dir == 0 ? +1 : -1;
  e->has_direction = bd_in_member(j, "direction") != NULL;
  if (st == BD_OK && e->headway > 0.0 && m->vehicles[index - 1].direction != e->direction) {
    bd_path p;
    bd_in_path_key(p, path, "headway");
    return bd_in_error(in, p,
                       "a headway needs the previous vehicle to travel the same "
                       "direction (give \"start\" for oncoming traffic)");
  }
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "initial_bounce", "1", range_bounce, &e->initial_bounce);
  if (st == BD_OK) st = parse_braking(in, j, path, e);
  if (st == BD_OK)
    st =
        bd_in_opt_quantity(in, j, path, "lateral_offset", "m", bd_in_range_any, &e->lateral_offset);
  if (st == BD_OK)
    st = bd_in_opt_quantity(in, j, path, "track_width", "m", bd_in_range_positive, &e->track_width);
  return st;
}

/* "roll_inertia": the bodies' roll inertias [kg m^2] (vehicle.h), one
 * quantity for a one-body vehicle or an array of one per body; a body with
 * a roll inertia rolls on a deck with width (vbi_deck.h). */
static bd_status parse_roll(bd_in *in, const cJSON *j, const char *path, bd_vehicle *v) {
  const cJSON *r = bd_in_member(j, "roll_inertia");
  if (!r) return BD_OK;
  bd_path p;
  bd_in_path_key(p, path, "roll_inertia");
  if (v->n_bodies == 0)
    return bd_in_error(in, p, "needs a vehicle with a sprung body (constant forces have none)");
  if (!cJSON_IsArray(r)) {
    if (v->n_bodies != 1)
      return bd_in_error(in, p, "give an array of %zu roll inertias, one per body", v->n_bodies);
    return bd_in_quantity(in, r, p, "kg.m2", bd_in_range_nonneg, &v->body[0].roll_inertia);
  }
  size_t n = 0;
  bd_status st = bd_in_array_of(in, r, p, "an array of one roll inertia per body", v->n_bodies,
                                v->n_bodies, &n);
  for (size_t b = 0; st == BD_OK && b < n; b++) {
    bd_path q;
    bd_in_path_index(q, p, b);
    st = bd_in_quantity(in, cJSON_GetArrayItem(r, (int)b), q, "kg.m2", bd_in_range_nonneg,
                        &v->body[b].roll_inertia);
  }
  return st;
}

/* A rigid tyre under an axle with mass is refused: each landing of the
 * wheel is then an impact without contact stiffness, and neither the time
 * step nor the modes converge (a quarter car with a rigid tyre and 100 kg
 * of unsprung mass gave a moment DAF of 416 on a smooth road; with axles of
 * 600 and 1000 kg on a class B road, 4e6 contact losses per crossing).  The
 * massless contact of the sprung mass and two-axle models is the
 * [HumarKashif1993] idealisation and stays. */
static bd_status rigid_tyre_mass(bd_in *in, const char *path, bd_vehicle_model model,
                               const bd_vehicle *v) {
  for (size_t j = 0; j < v->n_axles; j++) {
    if (!(v->tyre[j].rigid && v->axle[j].mass > 0.0)) continue;
    bd_path p;
    if (model == BD_VMODEL_QUARTER_CAR) {
      bd_in_path_key(p, path, "tyre_stiffness");
    } else if (model == BD_VMODEL_GENERAL) {
      snprintf(p, sizeof p, "%s.axles[%zu].tyre", path, j);
    } else {
      bd_in_path_key(p, path, "id");
    }
    return bd_in_error(in, p,
                       "a rigid tyre under axle %zu of %g kg: each landing of the wheel is an "
                       "impact without contact stiffness, and the DAF converges neither in the "
                       "time step nor in the modes; give the tyre its stiffness [N/m], or "
                       "use model \"sprung_mass\" (a massless contact)",
                       j, v->axle[j].mass);
  }
  return BD_OK;
}

bd_status bd_in_parse_vehicle(bd_in *in, const cJSON *j, const char *path, size_t index,
                              bd_model *m) {
  if (!cJSON_IsObject(j)) return bd_in_type_error(in, path, "an object", j);
  int model = 0; /* "model" absent: static axle forces */
  bd_status st = bd_in_opt_choice(in, j, path, "model", vehicle_model_names, &model);
  if (st == BD_OK) st = bd_in_check_keys(in, j, path, vehicle_models[model].keys);
  if (st != BD_OK) return st;
  bd_vehicle_entry *e = &m->vehicles[index];
  e->model = vehicle_models[model].kind;
  st = parse_vehicle_common(in, j, path, index, m, e);
  bd_force_vehicle fv;
  memset(&fv, 0, sizeof fv);
  if (st == BD_OK) st = vehicle_models[model].parse(in, j, path, e, &fv);
  if (st == BD_OK) st = parse_roll(in, j, path, &e->vehicle);
  if (st == BD_OK) st = rigid_tyre_mass(in, path, e->model, &e->vehicle);
  if (st != BD_OK) return st;
  if (e->initial_bounce != 0.0 && e->vehicle.n_bodies == 0) {
    bd_path p;
    bd_in_path_key(p, path, "initial_bounce");
    return bd_in_error(in, p, "needs a vehicle with a sprung body (model \"%s\" has none), got %g",
                       vehicle_models[model].model, e->initial_bounce);
  }
  if (!e->name[0]) snprintf(e->name, sizeof e->name, "%s", vehicle_models[model].model);
  size_t len = strlen(e->name);
  if (len >= sizeof e->vehicle.name) len = sizeof e->vehicle.name - 1;
  memcpy(e->vehicle.name, e->name, len);
  e->vehicle.name[len] = '\0';
  if (index == 0 && e->model == BD_VMODEL_FORCES) {
    m->vehicle = fv; /* up to BD_MAX_AXLES forces, as given */
    snprintf(m->vehicle.name, sizeof m->vehicle.name, "%s", e->name);
  }
  return BD_OK;
}

/* bd_model.vehicle of an interacting first vehicle: its static axle loads
 * and positions, for static extremes and the moving-force comparison. */