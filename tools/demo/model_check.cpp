#include "model_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pact::demo {

namespace {

// The q-quantile of v (the smallest value with at least a fraction q of v at or below it).
double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

ModelCheckTable model_check_table(const ModelCheck& check, int model) {
  ModelCheckTable table{};
  for (int st = 1; st <= 4; ++st) {
    for (int q = 0; q < kModelCheckQuantities; ++q) {
      std::vector<double> err;
      double e2 = 0.0, p2 = 0.0;
      for (const ModelCheckTick& t : check.ticks) {
        if (t.state != st) continue;
        const ModelPrediction& m = t.model[model];
        double e = 0.0, plant2 = 0.0;
        if (q < hal::kNumWrenchSites) {
          e = (m.force_N[q] - t.plant.force_N[q]).norm();
          plant2 = t.plant.force_N[q].squaredNorm();
        } else if (q < hal::kNumWrenchSites + 2) {
          const int o = q == hal::kNumWrenchSites ? 0 : 3;
          e = (m.momentum_rate.segment<3>(o) - t.plant.momentum_rate.segment<3>(o)).norm();
          plant2 = t.plant.momentum_rate.segment<3>(o).squaredNorm();
        } else if (q == hal::kNumWrenchSites + 2) {  // the joints' accelerations as one vector
          for (int j = 0; j < t.joints; ++j) {
            const double d = m.joint_accel_rad_s2[j] - t.plant.joint_accel_rad_s2[j];
            e += d * d;
            plant2 += t.plant.joint_accel_rad_s2[j] * t.plant.joint_accel_rad_s2[j];
          }
          e = std::sqrt(e);
        } else if (q == hal::kNumWrenchSites + 3) {
          e = (m.base_angular_accel_rad_s2 - t.plant.base_angular_accel_rad_s2).norm();
          plant2 = t.plant.base_angular_accel_rad_s2.squaredNorm();
        } else {  // the partner's two hands as one vector
          for (int h = 0; h < 2; ++h) {
            e += (m.partner_hand_accel_m_s2[h] - t.plant.partner_hand_accel_m_s2[h]).squaredNorm();
            plant2 += t.plant.partner_hand_accel_m_s2[h].squaredNorm();
          }
          e = std::sqrt(e);
        }
        err.push_back(e);
        e2 += e * e;
        p2 += plant2;
      }
      ErrorStats& s = table[st - 1][q];
      s.ticks = static_cast<int>(err.size());
      if (s.ticks == 0) continue;
      s.rms = std::sqrt(e2 / s.ticks);
      s.plant_rms = std::sqrt(p2 / s.ticks);
      s.p95 = percentile(err, 0.95);
      s.p99 = percentile(err, 0.99);
    }
  }
  return table;
}

void print_model_check(const ModelCheckTable& table, const char* title) {
  std::printf("%s\n%-6s", title, "state");
  for (const char* n : kModelCheckNames) std::printf(" %20s", n);
  std::printf("\n%-6s", "");
  for (int q = 0; q < kModelCheckQuantities; ++q) std::printf(" %20s", "rms / p99 (plant)");
  std::printf("\n");
  for (int st = 0; st < 4; ++st) {
    if (table[st][0].ticks == 0) continue;
    std::printf("%-6d", st + 1);
    for (const ErrorStats& s : table[st]) {
      char cell[40];
      std::snprintf(cell, sizeof cell, "%.1f / %.1f (%.1f)", s.rms, s.p99, s.plant_rms);
      std::printf(" %20s", cell);
    }
    std::printf("\n");
  }
  std::printf("\n");
}

void print_model_check_legend() {
  std::printf(
      "Each cell: the error's RMS and 99th percentile over the state's ticks, and the plant's RMS "
      "in brackets. Forces on the robot at each wrench site, world axes (the model's f* for the "
      "torque sent; a site that is none of its contacts counts as zero); dl and dk: the robot's "
      "momentum rate, linear and angular about its CoM (the model's A tau + b_H + c); dds: the "
      "robot's joint accelerations as one vector, dw_B its base's angular acceleration (the "
      "model's M^-1 (B tau + Q^T f* - h); the plant's velocity change over the step); H hands: the "
      "partner's two hands' accelerations as one vector (the plant's: second differences of "
      "their positions).\n");
}

bool write_model_check_csv(const ModelCheck& check, const std::string& path, int model) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "time_s,state");
  const char* sites[] = {"l_hand", "r_hand", "l_sole", "r_sole", "l_thigh", "r_thigh"};
  for (const char* s : sites) {
    for (const char* w : {"model", "plant"}) {
      for (const char* ax : {"x", "y", "z"}) std::fprintf(f, ",%s_f%s_%s_N", s, ax, w);
    }
  }
  for (const char* w : {"model", "plant"}) {
    for (const char* c : {"dl_x_N", "dl_y_N", "dl_z_N", "dk_x_Nm", "dk_y_Nm", "dk_z_Nm"})
      std::fprintf(f, ",%s_%s", c, w);
  }
  for (const char* w : {"model", "plant"}) {
    for (const char* ax : {"x", "y", "z"}) std::fprintf(f, ",dw_B_%s_rad_s2_%s", ax, w);
  }
  for (const char* w : {"model", "plant"}) {
    for (const char* hand : {"l", "r"}) {
      for (const char* ax : {"x", "y", "z"}) std::fprintf(f, ",H_%s_hand_a%s_m_s2_%s", hand, ax, w);
    }
  }
  const int joints = check.ticks.empty() ? 0 : check.ticks.front().joints;
  for (const char* w : {"model", "plant"}) {
    for (int j = 0; j < joints; ++j) std::fprintf(f, ",dds_%d_rad_s2_%s", j, w);
  }
  std::fprintf(f, "\n");
  for (const ModelCheckTick& t : check.ticks) {
    std::fprintf(f, "%.3f,%d", t.time_s, t.state);
    for (int s = 0; s < hal::kNumWrenchSites; ++s) {
      for (const auto* v : {&t.model[model].force_N[s], &t.plant.force_N[s]}) {
        for (int k = 0; k < 3; ++k) std::fprintf(f, ",%.4f", (*v)(k));
      }
    }
    for (const auto* v : {&t.model[model].momentum_rate, &t.plant.momentum_rate}) {
      for (int k = 0; k < 6; ++k) std::fprintf(f, ",%.4f", (*v)(k));
    }
    for (const auto* v : {&t.model[model], &t.plant}) {
      for (int k = 0; k < 3; ++k) std::fprintf(f, ",%.4f", v->base_angular_accel_rad_s2(k));
    }
    for (const auto* v : {&t.model[model], &t.plant}) {
      for (const Eigen::Vector3d& a : v->partner_hand_accel_m_s2) {
        for (int k = 0; k < 3; ++k) std::fprintf(f, ",%.4f", a(k));
      }
    }
    for (const auto* v : {&t.model[model], &t.plant}) {
      for (int j = 0; j < joints; ++j) std::fprintf(f, ",%.4f", v->joint_accel_rad_s2[j]);
    }
    std::fprintf(f, "\n");
  }
  return std::fclose(f) == 0;
}

}  // namespace pact::demo
