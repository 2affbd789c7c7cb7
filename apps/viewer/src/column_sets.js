// The column sets the page expects, what each is for, and which of them a run's log lacks.
// Joint columns follow the URDF: q_<joint name> for each moving joint.

export function observerNames(run) {
  const names = [];
  for (const c of run.columns.keys()) {
    const m = /^f_ext_(.+)_x$/.exec(c);
    if (m && m[1] !== 'true' && run.has(`f_ext_${m[1]}_y`) && run.has(`f_ext_${m[1]}_z`)) names.push(m[1]);
  }
  return names;
}

export function expectedSets(jointNames) {
  return [
    { what: 'the torso pose of the 3D robot', cols: ['base_x', 'base_y', 'base_z', 'roll', 'pitch', 'yaw'] },
    { what: 'the joint angles of the 3D robot', cols: jointNames.map((j) => 'q_' + j) },
    { what: 'the velocity plot', cols: ['base_vx', 'base_vy', 'base_vz'] },
    { what: 'the contact forces (arrows and plot)', cols: ['grf_left_x', 'grf_left_y', 'grf_left_z', 'grf_right_x', 'grf_right_y', 'grf_right_z'] },
  ];
}

// [{what, missing: [column names]}] for the sets with at least one missing column.
export function missingColumns(run, jointNames) {
  return expectedSets(jointNames)
    .map((s) => ({ what: s.what, missing: s.cols.filter((c) => !run.has(c)) }))
    .filter((s) => s.missing.length > 0);
}
