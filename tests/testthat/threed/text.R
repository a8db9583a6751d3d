# text3d in the persistent material's colour, with adj and pos, and a bigger cex.
points3d(c(-1, 0, 1), c(0, 0, 0), c(0, 0, 0), size = 6, color = "red")
text3d(-1, 0, 0, "left", adj = 1)
text3d(0, 0, 0, "above", pos = 3, color = "blue")
text3d(1, 0, 0, "right", adj = 0, cex = 1.5)
text3d(0, -0.8, 0, "BIG", cex = 2.5, color = "darkgreen")
