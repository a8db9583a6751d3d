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
)

# Pictures that differ from rgl's for a known reason ("<topic>-<k>"). Each must still
# differ.
example_pictures_differ <- c(
  "bg-1" = paste("the background sphere: rgl 1.0.1 draws it as a sphere around the data",
                 "with the texture seen from outside, rglvtk (SPEC 6, classic RGL) from",
                 "inside, so another part of the texture fills the view"),
  "shapelist3d-1" = paste("rgl 1.0.1 stores col = 1:5 in each mesh's material as 'col',",
                          "which its shade3d() does not read, so it draws all ten black;",
                          "rglvtk colours them from the palette, as the help page says"),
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

# Examples that draw part of their pictures only with a suggested package
# (R CMD check may run the suite without it): skipped when it is missing.
example_needs <- c(ellipse3d = "MASS")

only_topics <- strsplit(Sys.getenv("RGLVTK_EXAMPLES_ONLY"), ",")[[1]]
for (topic in names(example_scripts)) {
  if (length(only_topics) && !topic %in% only_topics) next
  test_that(sprintf("rgl's example for %s runs and looks like rgl's picture", topic), {
    if (topic %in% names(example_needs)) skip_if_not_installed(example_needs[[topic]])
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
