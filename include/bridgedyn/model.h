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

#define BD_MAX_AXLES 32
#define BD_MAX_SPEEDS 4096
#define BD_MAX_OUTPUT_SECTIONS 32
#define BD_TEXT_MAX 128

typedef struct {
  char name[BD_TEXT_MAX];
  char bridge_id[BD_TEXT_MAX];
  char designer[BD_TEXT_MAX];
  char checker[BD_TEXT_MAX];
  char date[BD_TEXT_MAX];
  int us_units; /* display units of reports: 0 SI, 1 US customary */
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
  /* derived */
  double modular_ratio;    /* n = E_steel / E_concrete [-] (composite) */
  double neutral_axis;     /* height of the composite neutral axis above girder bottom [m] */
  double EI;               /* [N m^2] */
  double mass_per_length;  /* incl. superimposed dead load [kg/m] */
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
  size_t steps_per_crossing;
  double mode_fraction;
  double free_vibration_time;  /* [s] */
  size_t sections_per_span;
  size_t n_output_sections;
  double output_section[BD_MAX_OUTPUT_SECTIONS]; /* [m] */
} bd_analysis;

typedef struct {
  size_t n_lanes;
  double lane_width;   /* [m] */
} bd_lanes;

typedef struct {
  bd_project project;
  bd_bridge bridge;
  size_t n_sections;                 /* one per span, or one for all */
  bd_section section[BD_MAX_SPANS];  /* as given, with derived EI and mass */
  bd_lanes lanes;
  bd_force_vehicle vehicle;          /* the vehicle as static axle forces */
  bd_speeds speeds;
  bd_analysis analysis;
  char source_file[1024];
  char sha256[65];                   /* of the input file */
} bd_model;

/* Defaults of every optional field (documented in README). */
void bd_model_default(bd_model *m);

#endif
