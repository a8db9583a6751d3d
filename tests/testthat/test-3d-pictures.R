# The *3d scripts of tests/testthat/threed/ under rglvtk, compared with the pictures rgl
# 1.0.1 drew of them (tests/testthat/ref/3d/, made by tools/3d-references.R) by the
# comparison of helper-compare.R. Each runs after open3d() on a 256 x 256 device, as the
# references do.

threed_dir <- test_path("threed")
threed_ref_dir <- test_path("ref", "3d")
threed_scripts <- sort(list.files(threed_dir, pattern = "\\.R$", full.names = TRUE))
names(threed_scripts) <- sub("\\.R$", "", basename(threed_scripts))

# Where rglvtk's picture differs from rgl 1.0.1's for a known reason: the script must
# still run; its comparison must still say "differ" (strict, so that a fix shows here).
# (text left it when labels were placed on the font's baseline and ascender, as rgl's.)
threed_known_differences <- c(
)

render_threed <- function(name) {
  close_all()
  id <- open3d(windowRect = c(0, 0, 256, 256), offscreen = TRUE)
  on.exit(if (id %in% rglvtk:::rglvtk_device_ids()) close3d(id))
  error <- tryCatch({
    sys.source(threed_scripts[[name]], envir = new.env(parent = globalenv()),
               keep.source = FALSE)
    NULL
  }, error = function(e) conditionMessage(e))
  dir <- file.path(tempdir(), "rglvtk-3d")
  dir.create(dir, showWarnings = FALSE)
  png_file <- tempfile(paste0(name, "-"), tmpdir = dir, fileext = ".png")
  snapshot3d(png_file)
  list(png = png_file, error = error)
}

# RGLVTK_3D_ONLY=a,b runs only those scripts (while working on them).
only_scripts <- strsplit(Sys.getenv("RGLVTK_3D_ONLY"), ",")[[1]]
for (name in names(threed_scripts)) {
  if (length(only_scripts) && !name %in% only_scripts) next
  test_that(sprintf("*3d script %s runs and looks like rgl's picture", name), {
    ref <- file.path(threed_ref_dir, paste0(name, ".png"))
    expect(file.exists(ref), sprintf(
      "no reference %s: run Rscript tools/3d-references.R --only=%s", ref, name))
    skip_if_not(file.exists(ref))
    result <- render_threed(name)
    expect(is.null(result$error), sprintf("%s stopped with an error: %s", name,
                                          paste(result$error, collapse = " ")))
    if (name %in% names(threed_known_differences)) {
      cmp <- compare_with_reference(result$png, ref)
      expect(cmp$verdict == "differ", sprintf(
        "%s now looks like rgl's picture (%s): take it off threed_known_differences",
        name, format_comparison(cmp)))
    } else {
      expect_like_reference(result$png, ref, paste0("3d-", name, ".png"))
    }
  })
}
