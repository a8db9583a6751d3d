# plot3d types "h" (segments from z = 0) and "l" (a line), a data frame, add = TRUE.
t <- seq(0, 2 * pi, length.out = 25)
d <- data.frame(x = cos(t), y = sin(t), z = 1 + t / 4)
plot3d(d, type = "h", col = "blue", lwd = 2)
plot3d(d$x * 0.5, d$y * 0.5, d$z, type = "l", col = "red", add = TRUE)
plot3d(d$x * 0.5, d$y * 0.5, d$z, type = "p", size = 6, add = TRUE)
