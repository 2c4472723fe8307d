# expected error: 4:23: end_effector.ball_bearing_model: unknown bearing model 'cone'; valid values: isotropic, per_dof
name: bearing_model
end_effector:
  ball_bearing_model: cone
