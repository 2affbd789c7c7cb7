// MujocoUrdfLoader: merging the links on fixed joints (fuse_fixed_links, what MujocoPlant steps)
// leaves the dynamics as they are: against the unmerged model (every URDF link a MuJoCo body,
// MuJoCo's own composition of the fixed joints), the mass matrix, the bias forces and the foot
// spheres' positions agree at random states, and so do the feet's contact weights
// (KeepFootWeights), on every test URDF.
#include "plants/mujoco_urdf_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "tests/plants/plant_test_util.h"

namespace braver {
namespace {

using testing::ModelPath;

struct Engine {
  MjModelPtr model;
  MjDataPtr data;
};

Engine Load(const std::string& path, const UrdfModel& urdf, bool fuse) {
  MujocoUrdfOptions options;
  options.fuse_fixed_links = fuse;
  MujocoUrdfLoader loader(path, urdf, options);
  Engine e;
  e.model = loader.Release();
  e.data.reset(mj_makeData(e.model.get()));
  mj_setConst(e.model.get(), e.data.get());
  if (fuse) MujocoUrdfLoader::KeepFootWeights(urdf, e.model.get(), e.data.get());
  return e;
}

class MergedLinksTest : public ::testing::TestWithParam<std::string> {};

TEST_P(MergedLinksTest, DynamicsAreThoseOfTheUnmergedModel) {
  const std::string path = ModelPath(GetParam());
  const UrdfModel urdf = UrdfModel::FromFile(path);
  Engine links = Load(path, urdf, false), merged = Load(path, urdf, true);
  const mjModel* ml = links.model.get();
  const mjModel* mm = merged.model.get();
  EXPECT_EQ(mm->nbody, static_cast<int>(urdf.bodies().size()) + 1);
  EXPECT_EQ(ml->nbody, static_cast<int>(urdf.links().size()) + 1);
  ASSERT_EQ(mm->nq, ml->nq);
  ASSERT_EQ(mm->nv, ml->nv);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst_m = 0.0, worst_bias = 0.0, worst_foot = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> qpos(ml->nq), qvel(ml->nv);
    for (double& x : qpos) x = u(rng);
    for (double& x : qvel) x = 3.0 * u(rng);
    mju_normalize4(qpos.data() + 3);  // the free joint's quaternion
    for (Engine* e : {&links, &merged}) {
      mjData* d = e->data.get();
      const mjModel* m = e->model.get();
      for (int j = 0; j < m->njnt; ++j) {
        // same joint names in both; the root's name is MuJoCo's default (none): address 0
        const char* name = mj_id2name(m, mjOBJ_JOINT, j);
        const int jl = name ? mj_name2id(ml, mjOBJ_JOINT, name) : 0;
        const int qa = m->jnt_qposadr[j], qs = ml->jnt_qposadr[jl];
        const int va = m->jnt_dofadr[j], vs = ml->jnt_dofadr[jl];
        const int nq = m->jnt_type[j] == mjJNT_FREE ? 7 : 1, nv = m->jnt_type[j] == mjJNT_FREE ? 6 : 1;
        for (int i = 0; i < nq; ++i) d->qpos[qa + i] = qpos[qs + i];
        for (int i = 0; i < nv; ++i) d->qvel[va + i] = qvel[vs + i];
      }
      mj_forward(m, d);
    }
    // Both models number their joints alike (the merge removes bodies, not joints).
    std::vector<double> full_l(ml->nv * ml->nv), full_m(mm->nv * mm->nv);
    mj_fullM(ml, full_l.data(), links.data->qM);
    mj_fullM(mm, full_m.data(), merged.data->qM);
    for (int i = 0; i < ml->nv * ml->nv; ++i) worst_m = std::max(worst_m, std::abs(full_l[i] - full_m[i]));
    for (int i = 0; i < ml->nv; ++i) {
      worst_bias = std::max(worst_bias, std::abs(links.data->qfrc_bias[i] - merged.data->qfrc_bias[i]));
    }
    for (const FootSphere& f : urdf.feet()) {
      const int gl = MujocoUrdfLoader::FootGeom(*ml, urdf, f), gm = MujocoUrdfLoader::FootGeom(*mm, urdf, f);
      for (int i = 0; i < 3; ++i) {
        worst_foot = std::max(worst_foot, std::abs(links.data->geom_xpos[3 * gl + i] - merged.data->geom_xpos[3 * gm + i]));
      }
      EXPECT_DOUBLE_EQ(mm->geom_size[3 * gm], f.radius);
      // The contacts' softness: the foot's weight as MuJoCo computes it for the unmerged model.
      const int bl = ml->geom_bodyid[gl], bm = mm->geom_bodyid[gm];
      EXPECT_NEAR(mm->body_invweight0[2 * bm], ml->body_invweight0[2 * bl], 1e-12 * ml->body_invweight0[2 * bl]);
      EXPECT_NEAR(mm->body_invweight0[2 * bm + 1], ml->body_invweight0[2 * bl + 1], 1e-12 * ml->body_invweight0[2 * bl + 1]);
    }
  }
  std::printf("%s: merged vs unmerged max |dM| %.2e, |d bias| %.2e, |d foot| %.2e m\n", GetParam().c_str(), worst_m,
              worst_bias, worst_foot);
  EXPECT_LT(worst_m, 1e-10);
  EXPECT_LT(worst_bias, 1e-9);
  EXPECT_LT(worst_foot, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Models, MergedLinksTest,
                         ::testing::Values("braver.urdf", "test_biped.urdf", "test_hopper.urdf"));

TEST(MujocoUrdfLoaderTest, MergingNeedsARootJoint) {
  const std::string path = ModelPath("braver.urdf");
  const UrdfModel urdf = UrdfModel::FromFile(path);
  MujocoUrdfOptions options;
  options.root_joint = "";
  options.fuse_fixed_links = true;
  EXPECT_THROW(MujocoUrdfLoader(path, urdf, options), std::runtime_error);
}

}  // namespace
}  // namespace braver
