// A physics as the driver sees it: what it reports (frame fields, series columns with their values,
// console lines, summary entries, checkpoint items), and, for the one that keeps the run's clock,
// how it steps. The driver composes these; it never asks which physics exist.
#pragma once
#include <string>

#include "hydrofrac/core/archive.hpp"
#include "hydrofrac/core/json.hpp"
#include "hydrofrac/core/report.hpp"

namespace hydrofrac {

class Stepper;

class Physics {
 public:
  virtual ~Physics() = default;
  // The one that keeps the run's clock; the last built physics that has one drives the run.
  virtual Stepper* stepper() { return nullptr; }
  virtual void ready() {}                     // every physics is built and joined: last checks
  virtual void before_step(double /*dt*/) {}  // ahead of each step of the clock (dt: its size, s)
  virtual void after_step(const Stepper& /*clock*/) {}  // once the clock has stepped (a physics it drives)
  // The physics that owns the output geometry fills it (the first to answer true is taken).
  virtual bool output_mesh(OutputMesh& /*mesh*/, OutputLayout& /*layout*/) const { return false; }
  virtual void frame_fields(const OutputLayout& /*layout*/, FieldFrame& /*frame*/) const {}
  // Its series columns, given the clock (a physics that is driven by another reports less).
  virtual void series(const Stepper& /*clock*/, SeriesRow& /*row*/) const {}
  virtual void start_lines(const Stepper& /*clock*/, Lines& /*lines*/) const {}
  virtual void end_lines(const Stepper& /*clock*/, Lines& /*lines*/) const {}
  // Entries of summary.json: at its top level and in its "mesh" object.
  virtual void summary(JsonObject& /*top*/, JsonObject& /*mesh*/) const {}
  virtual void archive(StateArchive& /*a*/) {}
  // The pressure the run's peak follows (injection or cavity) and what it is called; false: none here.
  virtual bool watched_pressure(double& /*pressure*/, std::string& /*what*/) const { return false; }
  virtual bool rock_broken() const { return false; }  // a peak after a break is the breakdown
};

// The clock of a run: the physics whose steps advance the simulated time, and when a series row is due.
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void step() = 0;
  virtual double time() const = 0;
  virtual long step_count() const = 0;
  virtual double next_dt() const = 0;  // s, for the other physics' before_step
  virtual bool reached_end() const = 0;
  virtual double frame_time() const { return time(); }
  // Rows: written at the start or not; whether one is due now (rows every series_interval after the
  // last, next_row: the time of the next); the time and step it stands for.
  virtual bool initial_row() const = 0;
  virtual bool row_due(double next_row) const = 0;
  virtual double row_time() const { return time(); }
  virtual long row_step() const { return step_count(); }
  virtual const char* step_name() const = 0;  // "flow step", "coupling step", ... for messages
  // Wall time of the steps (steps_s, without output), split as this clock knows it, into "wall_time"
  // and the console's done line.
  virtual void wall_split(double steps_s, JsonObject& wall, std::string& line) const = 0;
};

}  // namespace hydrofrac
