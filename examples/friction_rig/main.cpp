// The friction test rig (docs/friction-fit.md): runs the standard motions of
// leg 1 through the Simbody virtual prototype with friction in its prismatic
// joints, adds seeded noise and outliers, and writes the reference data and
// the true parameters beside them:
//   build/examples/friction_rig [--lander FILE] [--noise N] [--outliers SHARE] [--outlier-size N] [--seed S] -o DIR
// then: lander-gait fit-friction --lander FILE --data DIR/friction_data.csv --truth DIR/friction_truth.yaml -o DIR/fit
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

#include "landergait/common/file_output.hpp"
#include "landergait/friction_rig.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/model/lander_io.hpp"

int main(int argc, char** argv) {
  using namespace landergait;
  CLI::App app{"Friction test rig: reference data from the Simbody virtual prototype"};
  std::string lander_file, out_dir;
  RigNoise noise;
  app.add_option("--lander", lander_file, "Lander file (YAML); default: the embedded reference lander (its friction is the truth)");
  app.add_option("--noise", noise.force_std, "Gaussian force noise, N (1 sigma)")->capture_default_str();
  app.add_option("--outliers", noise.outlier_share, "Share of samples with an outlier, [0, 1]")->capture_default_str();
  app.add_option("--outlier-size", noise.outlier_size, "Outliers add +-(1..2) x this, N")->capture_default_str();
  app.add_option("--seed", noise.seed, "Seed of the noise")->capture_default_str();
  app.add_option("-o,--output", out_dir, "Output folder")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    if (!(noise.force_std >= 0.0) || !(noise.outlier_share >= 0.0 && noise.outlier_share <= 1.0) || !(noise.outlier_size >= 0.0))
      throw InputError("--noise and --outlier-size must be >= 0 N, --outliers in [0, 1]");
    const LanderModel lander = lander_file.empty() ? default_lander() : load_lander(lander_file);
    fitting::FrictionData data = run_friction_rig(lander, 0, standard_rig_motions(lander, 0));
    add_rig_noise(data, noise);
    std::filesystem::create_directories(out_dir);
    const std::string csv = out_dir + "/friction_data.csv", truth = out_dir + "/friction_truth.yaml";
    // Checked and atomic writes (a full disk is an error, never a partial file).
    write_file_atomically(csv, [&](std::ostream& out) {
      out << "# friction rig: leg 1 of " << lander.name << ", noise " << noise.force_std << " N, outliers " << noise.outlier_share << " of +-"
          << noise.outlier_size << "..2x N, seed " << noise.seed << "\n";
      fitting::write_friction_csv(out, data);
    });
    write_file_atomically(truth, [&](std::ostream& out) { fitting::write_friction_truth(out, rig_truth(lander, 0)); });
    std::cout << "wrote " << data.samples.size() << " samples of " << data.motions().size() << " motions to " << csv << ", the truth to " << truth << "\n";
  } catch (const std::exception& e) {
    std::cerr << "friction_rig: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
