// pcrit geometry: the funnel of the scene, its derived dimensions and its seeded particles.
#include <cstdio>
#include <iostream>

#include "apps/cli_common.hpp"
#include "solver/geometry/funnel.hpp"
#include "solver/geometry/seeding.hpp"
#include "solver/io/vtk_writer.hpp"
#include "solver/scene/scene_fields.hpp"

namespace pcrit::cli {

Command register_geometry(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "geometry",
      "Build the funnel of the scene (one periodic unit, paper Fig. 3) and report its dimensions [µm], fluid volume "
      "[µm³] and particle counts by kind; optionally write the particles as VTK for ParaView.");
  auto scene = std::make_shared<Scene>();
  auto json_path = std::make_shared<std::string>();
  auto vtk_path = std::make_shared<std::string>();
  add_scene_options(sub, scene);
  add_json_option(sub, *json_path);
  sub->add_option("--vtk", *vtk_path, "write fluid and wall particles to this .vtp file (ParaView)");
  return {sub, [scene, json_path, vtk_path]() {
            validate_scene(*scene);
            const Funnel funnel(scene->geometry);
            const double d = scene->spacing_m();
            const double depth = 2.0 * scene->fluid.h_over_d * d;  // kernel support 2h
            const SeededParticles seeded = seed_particles(funnel, d, depth);
            const double seeded_volume = seeded.fluid.size() * seeded.particle_volume_m3;
            const double um = 1e6;
            std::printf("funnel unit (T = %.3f µm, w = %.3f µm, d = %.4f µm)\n", scene->geometry.t_m * um,
                        scene->geometry.w_m * um, d * um);
            std::printf("  unit length L            %8.3f µm\n", funnel.length_m() * um);
            std::printf("  chamber width W          %8.3f µm\n", funnel.chamber_width_m() * um);
            std::printf("  taper start width        %8.3f µm\n", funnel.taper_start_width_m() * um);
            std::printf("  taper wall angle         %8.3f°\n", funnel.taper_wall_angle_deg());
            std::printf("  upstream shoulder        %8.3f µm\n", funnel.upstream_shoulder_m() * um);
            std::printf("  downstream shoulder      %8.3f µm\n", funnel.downstream_shoulder_m() * um);
            std::printf("  tip corner radius        %8.3f µm (narrowest at x = %.3f µm)\n", funnel.tip_radius_m() * um,
                        funnel.narrowest_x_m() * um);
            std::printf("  fluid volume (analytic)  %8.2f µm³\n", funnel.fluid_volume_m3() * 1e18);
            std::printf("  fluid volume (seeded)    %8.2f µm³ (%+.2f %%)\n", seeded_volume * 1e18,
                        100.0 * (seeded_volume / funnel.fluid_volume_m3() - 1.0));
            std::printf("  fluid particles          %8zu\n", seeded.fluid.size());
            std::printf("  wall particles           %8zu (depth %.3f µm)\n", seeded.wall.size(), depth * um);
            nlohmann::json j = {
                {"t_m", scene->geometry.t_m},
                {"w_m", scene->geometry.w_m},
                {"spacing_m", d},
                {"lattice_spacing_m", {seeded.spacing_m.x(), seeded.spacing_m.y(), seeded.spacing_m.z()}},
                {"unit_length_m", funnel.length_m()},
                {"chamber_width_m", funnel.chamber_width_m()},
                {"taper_start_width_m", funnel.taper_start_width_m()},
                {"taper_wall_angle_deg", funnel.taper_wall_angle_deg()},
                {"upstream_shoulder_m", funnel.upstream_shoulder_m()},
                {"downstream_shoulder_m", funnel.downstream_shoulder_m()},
                {"tip_radius_m", funnel.tip_radius_m()},
                {"narrowest_x_m", funnel.narrowest_x_m()},
                {"fluid_volume_m3", funnel.fluid_volume_m3()},
                {"seeded_fluid_volume_m3", seeded_volume},
                {"wall_depth_m", depth},
                {"particles", {{"fluid", seeded.fluid.size()}, {"wall", seeded.wall.size()}}},
            };
            write_json(*json_path, j);
            if (!vtk_path->empty()) {
              VtpData v;
              v.points_m = seeded.fluid;
              v.points_m.insert(v.points_m.end(), seeded.wall.begin(), seeded.wall.end());
              std::vector<double> kind(seeded.fluid.size(), 0.0), sdf;
              kind.resize(v.points_m.size(), 1.0);
              for (const auto& p : v.points_m) sdf.push_back(funnel.sdf(p));
              v.scalars = {{"kind (0 fluid, 1 wall)", kind}, {"sdf_m", sdf}};
              write_vtp(*vtk_path, v);
            }
            return 0;
          }};
}

}  // namespace pcrit::cli
