/* bridgedyn/model.h - the whole analysis as described by an input file.
 *
 * Transparent, pointer-free structs filled by the io layer (bd_input_load)
 * and read by the CLI, the solvers and the report.  Every dimensional field
 * is SI, unit in brackets.  The input file format is documented in README.md
 * and schema/bridgedyn.schema.json.
 */
#ifndef BRIDGEDYN_MODEL_H
#define BRIDGEDYN_MODEL_H

#include <stddef.h>

#include "bridgedyn/bridge.h"
#include "bridgedyn/road.h"
#include "bridgedyn/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BD_MAX_AXLES 32
#define BD_MAX_SPEEDS 4096
#define BD_MAX_OUTPUT_SECTIONS 32
#define BD_MAX_RESPONSE_LINES 16 /* analysis.response_lines of a deck with width */
#define BD_TEXT_MAX 128
#define BD_MAX_VEHICLES 4      /* = BD_VBI_MAX_VEHICLES */
#define BD_MAX_FEATURES 16
#define BD_MAX_MEASURED 20000  /* points of a measured road profile */

typedef struct {
  char name[BD_TEXT_MAX];
  char bridge_id[BD_TEXT_MAX];
  char designer[BD_TEXT_MAX];
  char checker[BD_TEXT_MAX];
  char date[BD_TEXT_MAX];
  int us_units; /* display units of reports: 0 SI, 1 US customary */
  int page;     /* report page size: 0 the template's default, 1 A4, 2 Letter */
} bd_project;

/* How the section was given, kept for the report ("show the working"). */
typedef enum {
  BD_SECTION_DIRECT = 0,   /* EI and mass_per_length given */
  BD_SECTION_SLAB = 1,     /* solid rectangular slab: width x depth, E, density */
  BD_SECTION_COMPOSITE = 2,/* steel girders + concrete deck, transformed section */
  BD_SECTION_PROPERTIES = 3/* E, I, A, density (any shape by its properties) */
} bd_section_kind;

typedef struct {
  bd_section_kind kind;
  /* inputs (those of the kind; others 0) */
  double E;            /* Young's modulus [Pa] (slab/properties: the material; composite: concrete) */
  double density;      /* [kg/m^3] (concrete for composite) */
  double width;        /* slab or deck width [m] */
  double depth;        /* slab or deck thickness [m] */
  double I;            /* second moment of area [m^4] (properties; derived otherwise) */
  double area;         /* cross-section area [m^2] */
  double E_steel;      /* [Pa] composite */
  double steel_density;/* [kg/m^3] composite */
  size_t n_girders;    /* composite */
  double girder_area;  /* one girder [m^2] */
  double girder_I;     /* one girder about its own centroid [m^4] */
  double girder_depth; /* [m] */
  double haunch;       /* gap between girder top and slab soffit [m] */
  double superimposed_dead_load; /* surfacing, barriers [kg/m] */
  double concrete_strength;/* characteristic strength f_ck (EN) or f'c (ACI) [Pa]; 0: E given */
  char E_rule[32];         /* rule that gave E from the strength ("en1992-1-1.ecm",
                              "aci318.ec"); "" when E was given */
  /* derived */
  double modular_ratio;    /* n = E_steel / E_concrete [-] (composite) */
  double neutral_axis;     /* height of the composite neutral axis above girder bottom [m] */
  double EI;               /* [N m^2] */
  double mass_per_length;  /* incl. superimposed dead load [kg/m] */
  /* torsion (bridge type beam_torsion; 0 = not given): inputs, then derived by
   * bd_section_torsion */
  double GJ;                 /* [N m^2] */
  double polar_inertia;      /* [kg m^2/m] */
  double radius_of_gyration; /* polar, of the mass per length [m]: I_p = m r^2 */
} bd_section;

typedef struct {
  size_t n_axles;
  double load[BD_MAX_AXLES];   /* static axle load [N] */
  double offset[BD_MAX_AXLES]; /* distance behind the front axle [m] */
  char name[BD_TEXT_MAX];
} bd_force_vehicle;

typedef struct {
  size_t n;
  double v[BD_MAX_SPEEDS]; /* [m/s], ascending */
} bd_speeds;

typedef struct {
  size_t n_modes;
  size_t elements_per_span;
  int modes_method;            /* bd_modes_method */
  double dt;                   /* [s], 0 = rule */
  size_t steps_per_crossing;   /* 0 = each solver's default (bd_mf_params_default,
                                  bd_vbi_params_default) */
  double mode_fraction;        /* 0 = each solver's default (as above) */
  int integrator;              /* bd_vbi_integrator of the interaction (vbi.h) */
  double free_vibration_time;  /* [s] */
  size_t sections_per_span;
  size_t n_output_sections;
  double output_section[BD_MAX_OUTPUT_SECTIONS]; /* [m] */
  /* the response lines across a deck with width (girder lines, edges):
     transverse y [m] within +-width/2, sorted descending (left first);
     0 lines = the default set of bd_simulate_deck_points (simulate.h) */
  size_t n_response_lines;
  double response_line[BD_MAX_RESPONSE_LINES]; /* [m] */
  /* vehicle-bridge interaction (bd_vbi_params) */
  double vehicle_mode_fraction; /* dt <= this x period of the highest vehicle mode (0.05) */
  int convergence_check;        /* 1: rerun one speed with dt/2 and report (default 1) */
  /* statistics over road profiles */
  double characteristic_k;      /* characteristic DAF = mean + k sigma (default 2.0) */
  double confidence;            /* of the CI of the mean (default 0.95) */
} bd_analysis;

/* The vehicle model named in the input ("model" key). */
typedef enum {
  BD_VMODEL_FORCES = 0,      /* constant axle forces: no interaction */
  BD_VMODEL_SPRUNG_MASS = 1, /* [HumarKashif1993]: mass, frequency, damping_ratio */
  BD_VMODEL_QUARTER_CAR = 2, /* sprung + unsprung mass, suspension, tyre */
  BD_VMODEL_TWO_AXLE = 3,    /* [HumarKashif1993] section 5.3 */
  BD_VMODEL_LIBRARY = 4,     /* rules/vehicles/<id>.json */
  BD_VMODEL_GENERAL = 5      /* bodies/axles/joints given inline */
} bd_vehicle_model;

/* One vehicle of the traffic on the bridge. */
typedef struct {
  bd_vehicle_model model;
  char library_id[64];     /* BD_VMODEL_LIBRARY: file rules/vehicles/<id>.json */
  char name[BD_TEXT_MAX];
  bd_vehicle vehicle;      /* the planar model (forces: n_bodies = 0) */
  size_t lane;             /* lane index, 0-based (default 0) */
  int has_start;           /* start_x given */
  double start_x;          /* front-axle position at t = 0 [m] (x = 0: bridge entry) */
  double headway;          /* >0: start this far behind the previous vehicle's
                              front axle [m] (convoy; used when has_start = 0) */
  int has_speed;           /* 1: own constant speed, not the sweep speed */
  double speed;            /* [m/s] */
  int direction;           /* +1 left to right (default), -1 right to left */
  int has_direction;       /* 1: "direction" given; else the design envelopes the
                              static extremes over both directions */
  double initial_bounce;   /* A_v of [HumarKashif1993] [-] (default 0) */
  int braking;             /* 1: braking as below */
  double brake_x;          /* front-axle position where braking starts [m] */
  double brake_ratio;      /* final braking force / weight [-] (default 0.6) */
  double brake_rise_time;  /* [s] (default 0.5) */
  double lateral_offset;   /* of the vehicle's centre line from its lane's [m] (default 0) */
  double track_width;      /* wheel-line spacing [m]; 0: BD_DECK_DEFAULT_TRACK (deck_mf.h) */
} bd_vehicle_entry;

/* The road surface and the Monte Carlo over it. */
typedef struct {
  int given;               /* a "road" object was present */
  bd_road_params params;   /* features/measured pointers NOT set here: call
                              bd_model_road_params() to get a usable copy */
  size_t n_profiles;       /* random profiles per speed (default 1; with a
                              random class default 10) */
  size_t n_features;
  bd_road_feature feature[BD_MAX_FEATURES];
  char measured_file[1024];/* CSV it came from ("" = none) */
  size_t n_measured;
  double measured_x[BD_MAX_MEASURED]; /* [m] */
  double measured_r[BD_MAX_MEASURED]; /* [m] positive up */
} bd_road_spec;

#define BD_MAX_LANES 8

typedef struct {
  size_t n_lanes;
  double lane_width;   /* [m] */
  int given;           /* a "lanes" object was present (design lists the default) */
  size_t n_positions;  /* 0: the default layout (bd_model_lane_y) */
  double position[BD_MAX_LANES]; /* lane centre lines, transverse y [m] (deck.h) */
} bd_lanes;

/* Options of the design job ("design" object; design.h).  Every field is
 * optional: a has_ flag 0 (or a count 0) means "not given", and the design
 * module takes the documented default and lists it as an assumption. */
#define BD_DESIGN_MAX_SPEEDS 16
#define BD_DESIGN_MAX_FEATURES 8
#define BD_DESIGN_N_EFFECTS 4       /* E1..E4 = bd_method1959_effect order */
#define BD_DESIGN_N_PROBABILITIES 8 /* order of bd_design_probability_name() */

typedef struct {
  char name[48];
  double spacing;      /* [m] > 0 */
} bd_design_feature;

typedef struct {
  int given;                       /* a "design" object was present */
  size_t n_speeds;
  double speed[BD_DESIGN_MAX_SPEEDS]; /* design speeds [m/s], ascending */
  size_t n_axles;                  /* axles per effect of the 1959 enumeration (0: rules) */
  int has_effect[BD_DESIGN_N_EFFECTS];
  double effect_pct[BD_DESIGN_N_EFFECTS]; /* overrides of E1..E4 [%] */
  int has_p_full;
  double p_full;                   /* [-] */
  int has_r;
  double r;                        /* [-] */
  int has_absorption;
  double absorption;               /* reduction of E3 [-] */
  int has_probability[BD_DESIGN_N_PROBABILITIES];
  double probability[BD_DESIGN_N_PROBABILITIES]; /* overrides [-] */
  size_t n_features;
  bd_design_feature feature[BD_DESIGN_MAX_FEATURES]; /* deck feature spacings */
  char material[16];               /* "steel", "rc", "pc", "composite", "timber", "other"; "" */
  int pedestrians;                 /* 1: the bridge carries pedestrians */
  int has_peak_acceleration;
  double peak_acceleration;        /* footbridge check [m/s^2] */
  int has_joint_distance;
  double joint_distance;           /* from an expansion joint [m] */
  char axle_vehicle[64];           /* library id of the single axle ("": default) */
  char loading[16];                /* design live load of r(L): "h20-s16" ("": default) or
                                      "hl93" (provision method-1959.loading-hl93) */
  char traffic_model[16];          /* p_full(L): "positions" ("": default) or "binomial" */
  int has_vehicle_frequency;
  double vehicle_frequency;        /* sprung-mass axle instead of the library [Hz] */
  int has_wheel_radius;
  double wheel_radius;             /* plank hub path [m] */
} bd_design_spec;

typedef struct {
  bd_project project;
  bd_bridge bridge;
  size_t n_sections;                 /* one per span, or one for all */
  bd_section section[BD_MAX_SPANS];  /* as given, with derived EI and mass */
  bd_lanes lanes;
  bd_force_vehicle vehicle;          /* the first vehicle as static axle forces */
  size_t n_vehicles;                 /* >= 1 ("vehicle" = a one-element list) */
  bd_vehicle_entry vehicles[BD_MAX_VEHICLES];
  bd_road_spec road;
  bd_speeds speeds;
  bd_analysis analysis;
  bd_design_spec design;             /* options of the design job */
  char source_file[1024];
  char sha256[65];                   /* of the input file */
} bd_model;

/* Defaults of every optional field (documented in README). */
void bd_model_default(bd_model *m);

/* 1 when the analysis is the moving-force solution of the foundation issue:
 * one vehicle of model "forces", no road (smooth), no braking. */
int bd_model_is_moving_force(const bd_model *m);

/* Transverse position y [m] (deck.h) of the centre line of lane i: the
 * given lanes.positions, else the lanes side by side centred on the deck
 * axis, lane 0 the leftmost (largest y): y_i = ((n - 1) / 2 - i) lane_width.
 * For the beam deck y changes nothing. */
double bd_model_lane_y(const bd_model *m, size_t lane);

/* Road profiles run per speed: road.n_profiles, at least 1 (a smooth or
 * deterministic road runs once). */
size_t bd_model_road_profiles(const bd_model *m);

/* Transverse position of vehicle i's centre line [m]: its lane's plus its
 * lateral_offset. */
double bd_model_vehicle_y(const bd_model *m, size_t i);

/* Wheel-line spacing of vehicle i on a 2-D deck [m]: its track_width, else
 * BD_DECK_DEFAULT_TRACK (deck_resp.h). */
double bd_model_vehicle_track(const bd_model *m, size_t i);

/* 1 when the road changes nothing under the wheels: no road, or one with no
 * random profile (class, gd_n0), no measured profile and no feature. */
int bd_model_road_is_smooth(const bd_model *m);

/* Front-axle position at t = 0 [m] of vehicle i: its "start", else
 * "headway" behind vehicle i-1's start x_front[i-1] (the same direction),
 * else the default: with a road -approach (forward) or L + exit (backward),
 * without one 0 or L.  The one rule of input validation and of the run. */
double bd_model_start(const bd_model *m, size_t i, const double *x_front);

/* A copy of m->road.params with the features and measured-profile pointers
 * set to m's arrays and bridge_length set to the bridge's length; valid
 * while m lives. */
bd_road_params bd_model_road_params(const bd_model *m);

#ifdef __cplusplus
}
#endif

#endif
