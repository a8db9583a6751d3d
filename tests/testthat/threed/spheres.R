# Lit spheres with the default material and light of open3d().
spheres3d(c(-1, 0, 1, 0), c(0, 0, 0, 1.2), c(0, 0, 0, 0.5), radius = c(0.4, 0.5, 0.4, 0.3),
          color = c("red", "green3", "blue", "orange"))
