# The model layer: the robot description (URDF to UrdfModel, read with urdfdom), the controller's
# RobotModel (M, h, J, CoM, centroidal inertia; pure Eigen) and the port and state types every
# block family shares. No physics engine here (the engines are the plants' folder, above this
# one). urdfdom is private (no public header here names one of its types).
braver_library(braver_model braver_framework)
target_link_libraries(braver_model PRIVATE urdfdom::urdfdom_model)
