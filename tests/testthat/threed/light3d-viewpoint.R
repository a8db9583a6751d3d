# Point lights relative to the viewer (viewpoint.rel = TRUE, eye coordinates: x right,
# y up, the viewer at the origin looking down -z) light spheres from above-left, after
# the view has turned: they stay where the viewer is. Diffuse only, with a dim
# directional fill light mixed in.
clear3d("lights")
spheres3d(c(-1.5, 0, 1.5), 0, 0, radius = 0.7, color = c("red", "white", "skyblue"),
          specular = "black")
view3d(theta = 60, phi = 35)
light3d(x = -4, y = 4, z = -6, diffuse = "white")
light3d(theta = 30, phi = -20, diffuse = "grey25", specular = "black")
