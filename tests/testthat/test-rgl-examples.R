# rgl 1.0.1's own help-page examples for the *3d API (tests/testthat/examples/, see
# helper-examples.R) run unchanged under rglvtk and look like the pictures rgl drew of
# them (tests/testthat/ref/examples/<topic>-<k>.png, one per device the example leaves
# open, made by tools/rgl-examples.R), by the comparison of helper-compare.R.

example_dir <- test_path("examples")
example_texture_dir <- file.path(example_dir, "textures")
example_ref_dir <- test_path("ref", "examples")
example_scripts <- sort(list.files(example_dir, pattern = "\\.R$", full.names = TRUE))
names(example_scripts) <- sub("\\.R$", "", basename(example_scripts))

# Examples that stop with an error under rglvtk, and why. Each must still stop (strict,
# so that a fix shows here); its pictures are not compared.
examples_not_running <- c(
  arrow3d = "arrow3d is not built yet",
  cylinder3d = "cylinder3d is not built yet",
  decorate3d = "shade3d and meshes are not built yet",
  ellipse3d = "ellipse3d is not built yet",
  material = "translate3d is not built yet",
  open3d = "shade3d and meshes are not built yet",
  par3d = "shade3d and meshes are not built yet",
  polygon3d = "polygon3d is not built yet",
  scene = "plot3d(tag = ) is refused: rglvtk's objects carry no tags",
  sprites = "shade3d and meshes are not built yet",
  triangulate = "triangulate is not built yet"
)

# Pictures that differ from rgl's for a known reason ("<topic>-<k>"). Each must still
# differ.
example_pictures_differ <- c(
  "bg-1" = paste("the background sphere: rgl 1.0.1 draws it as a sphere around the data",
                 "with the texture seen from outside, rglvtk (SPEC 6, classic RGL) from",
                 "inside, so another part of the texture fills the view"),
  "axes3d-2" = paste("rglvtk's tick labels of the four x axes are a few pixels wider apart",
                     "than rgl's (fonts), just past the comparison's limit"),
  "observer3d-1" = paste("example(surface3d) runs the example of the package that is loaded:",
                         "rglvtk's own surface3d example, not rgl's volcano"),
  "planes-2" = paste("rgl 1.0.1 keeps the bounding box it had when a clip plane is added",
                     "(until the data change); rglvtk clips the bounds at once, so the",
                     "box and the view shrink to the points left"),
  "texts-1" = paste("rgl 1.0.1 (under xvfb-run here) draws every family and font in one",
                    "font, without bold or italic; rglvtk draws DejaVu Sans, Serif and Mono",
                    "with bold and italic, so the labels' shapes and widths differ")
)

render_example <- function(topic) {
  close_all()
  assign("r3dDefaults", list(windowRect = example_window), envir = globalenv())
  on.exit({
    rm("r3dDefaults", envir = globalenv())
    close_all()
  })
  error <- run_example(example_scripts[[topic]], normalizePath(example_texture_dir))
  dir <- file.path(tempdir(), "rglvtk-examples")
  dir.create(dir, showWarnings = FALSE)
  pngs <- character()
  for (dev in sort(rgl.dev.list())) {
    rgl.set(dev)
    file <- tempfile(sprintf("%s-%d-", topic, length(pngs) + 1L), tmpdir = dir,
                     fileext = ".png")
    rgl.snapshot(file)
    pngs <- c(pngs, file)
  }
  list(error = error, pngs = pngs)
}

for (topic in names(example_scripts)) {
  test_that(sprintf("rgl's example for %s runs and looks like rgl's picture", topic), {
    refs <- sort(Sys.glob(file.path(example_ref_dir, paste0(topic, "-*.png"))))
    result <- render_example(topic)
    if (topic %in% names(examples_not_running)) {
      expect(!is.null(result$error), sprintf(
        "rgl's example %s now runs: take it off examples_not_running", topic))
      return(invisible())
    }
    expect(is.null(result$error), sprintf("rgl's example %s stopped with an error: %s",
                                          topic, paste(result$error, collapse = " ")))
    expect_equal(length(result$pngs), length(refs),
                 label = sprintf("the number of devices example %s leaves open", topic))
    for (k in seq_len(min(length(refs), length(result$pngs)))) {
      key <- sprintf("%s-%d", topic, k)
      if (key %in% names(example_pictures_differ)) {
        cmp <- compare_with_reference(result$pngs[k], refs[k])
        expect(cmp$verdict == "differ", sprintf(
          "%s now looks like rgl's picture (%s): take it off example_pictures_differ",
          key, format_comparison(cmp)))
      } else {
        expect_like_reference(result$pngs[k], refs[k], paste0("example-", key, ".png"))
      }
    }
  })
}
