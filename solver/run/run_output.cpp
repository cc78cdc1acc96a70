#include "solver/run/run_output.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>

#include "solver/common/errors.hpp"
#include "solver/io/vtk_writer.hpp"

namespace pcrit {

RunOutputWriter::RunOutputWriter(std::string dir, int vtk_every) : dir_(std::move(dir)), vtk_every_(vtk_every) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError("--out '" + dir_ + "': cannot create directory: " + ec.message());
  csv_.open(dir_ + "/trajectory.csv");
  if (!csv_) throw InputError("--out '" + dir_ + "': cannot write trajectory.csv");
  csv_ << "t_s,x_c_um,y_c_um,z_c_um,u_c_m_per_s,v_c_m_per_s,w_c_m_per_s,x_min_um,x_max_um,area_error,volume_error,"
          "max_strain,fluid_crossings\n"
       << std::setprecision(9);
  crossings_csv_.open(dir_ + "/crossings.csv");
  if (!crossings_csv_) throw InputError("--out '" + dir_ + "': cannot write crossings.csv");
  crossings_csv_ << "t_s,particle_id,phase,x_um,y_um,z_um,depth_um,wall_gap_um\n" << std::setprecision(9);
}

void RunOutputWriter::on_start(const CellInFunnel&) {}

void RunOutputWriter::on_sample(const TrajectorySample& s, const CellInFunnel& sys, long) {
  const double um = 1e6;
  csv_ << s.t_s << ',' << s.centre_m.x() * um << ',' << s.centre_m.y() * um << ',' << s.centre_m.z() * um << ','
       << s.velocity_m_per_s.x() << ',' << s.velocity_m_per_s.y() << ',' << s.velocity_m_per_s.z() << ','
       << s.x_min_m * um << ',' << s.x_max_m * um << ',' << s.errors.area_error << ',' << s.errors.volume_error << ','
       << s.errors.max_strain << ',' << s.crossings.size() << '\n';
  for (const Crossing& c : s.crossings)
    crossings_csv_ << s.t_s << ',' << c.id << ',' << (c.phase == sph::Phase::Plasma ? "plasma" : "cytoplasm") << ','
                   << c.position_m.x() * um << ',' << c.position_m.y() * um << ',' << c.position_m.z() * um << ','
                   << c.depth_m * um << ',' << c.wall_gap_m * um << '\n';
  if (vtk_every_ > 0 && samples_ % vtk_every_ == 0) write_frame(sys, s.t_s);
  ++samples_;
}

void RunOutputWriter::write_frame(const CellInFunnel& sys, double t) {
  const std::string n = std::to_string(membrane_frames_.size());
  VtpData m;
  m.points_m = sys.x_m;
  m.triangles = sys.membrane.mesh().triangles;
  m.vectors = {{"velocity_m_per_s", sys.v_m}};
  write_vtp(dir_ + "/membrane_" + n + ".vtp", m);
  membrane_frames_.emplace_back(t, "membrane_" + n + ".vtp");
  const sph::Particles& p = sys.fluid->particles();
  VtpData q;
  std::vector<double> phase, pressure;
  Vec3List vel;
  // The fluid is periodic in x and its particles are stored wrapped; the cell's own particles
  // (cytoplasm, membrane) are written at the image nearest the cell's centre, unwrapped like the
  // membrane frame, so that a cell past the period's end is drawn in one piece where it is.
  const double period_m = sys.funnel.length_m(), centre_x_m = sys.centre_m().x();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.phase[i] == sph::Phase::Wall) continue;
    Vec3 x = p.position(i);
    if (p.phase[i] == sph::Phase::Cytoplasm || p.phase[i] == sph::Phase::Membrane)
      x.x() += period_m * std::nearbyint((centre_x_m - x.x()) / period_m);
    q.points_m.push_back(x);
    vel.push_back(p.velocity(i));
    phase.push_back(static_cast<double>(p.phase[i]));
    pressure.push_back(p.p_pa[i]);
  }
  q.scalars = {{"phase (0 plasma, 1 cytoplasm, 2 membrane)", phase}, {"pressure_pa", pressure}};
  q.vectors = {{"velocity_m_per_s", vel}};
  write_vtp(dir_ + "/particles_" + n + ".vtp", q);
  particle_frames_.emplace_back(t, "particles_" + n + ".vtp");
  write_pvd(dir_ + "/membrane.pvd", membrane_frames_);
  write_pvd(dir_ + "/particles.pvd", particle_frames_);
}

void RunOutputWriter::on_finish(const RunSummary& summary, const CellInFunnel& sys) {
  if (vtk_every_ > 0) write_frame(sys, summary.t_sim_s);
  csv_.flush();
  crossings_csv_.flush();
}

}  // namespace pcrit
