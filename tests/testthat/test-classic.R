# Classic RGL scripts (tests/testthat/classic/, written after rgl 0.64 to 0.92 demos and
# help-page examples) run under rglvtk and compared with the pictures the real rgl 1.0.1
# drew of them (tests/testthat/ref/classic/, made by tools/classic-references.R). The
# comparison (helper-compare.R) is calibrated by variants rendered with rgl: some that a
# person calls the same picture, some that a person calls different.

classic_texture_dir <- make_classic_textures(file.path(tempdir(), "classic-textures"))
classic_ref_dir <- test_path("ref", "classic")
classic_renders <- new.env()

# Runs a script on a fresh 256 x 256 offscreen device and snapshots it. Returns the PNG's
# path and the error message, if the script stopped with one (the snapshot then shows
# what was drawn up to the error).
render_classic <- function(name, perturb = NULL) {
  close_all()
  id <- rgl.open(width = 256, height = 256, offscreen = TRUE)
  on.exit(if (id %in% rglvtk:::rglvtk_device_ids()) {
    rgl.set(id)
    rgl.close()
  })
  error <- tryCatch({
    run_classic_script(classic_scripts()[[name]], classic_texture_dir, perturb)
    NULL
  }, error = function(e) conditionMessage(e))
  dir <- file.path(tempdir(), "rglvtk-classic")
  dir.create(dir, showWarnings = FALSE)
  png_file <- tempfile(paste0(name, "-"), tmpdir = dir, fileext = ".png")
  if (id %in% rglvtk:::rglvtk_device_ids()) {
    rgl.set(id)
    rgl.snapshot(png_file)
  }
  list(png = png_file, error = error)
}

# The unperturbed rendering of a script, made once per run of this file.
classic_render <- function(name) {
  if (is.null(classic_renders[[name]])) classic_renders[[name]] <- render_classic(name)
  classic_renders[[name]]
}

# Where rglvtk's picture differs from rgl 1.0.1's on purpose or for a reason found and
# not fixed yet. These scripts must still run without an error; their comparison must
# still say "differ", so that a fix shows up here and the entry goes (strict, like an
# expected failure). Each reason is in the closing notes of the classic-fidelity issue.
classic_known_differences <- c(
  bbox = paste("SPEC 7 (thesis 5.5.2) puts each axis's ticks on the contour edge nearest",
               "the viewer; rgl 1.0.1 puts the z ticks on the lowest edge on screen"),
  "bg-envmap" = paste("rgl 1.0.1 draws the background sphere as a lit sphere around the",
                      "data, flattened in depth; classic RGL 0.64 and SPEC 6 draw it seen",
                      "from inside, around the viewer"),
  "bg-holo" = "the background sphere, as for bg-envmap",
  regression = "the background sphere, as for bg-envmap"
)

for (name in names(classic_scripts())) {
  test_that(sprintf("classic script %s runs and looks like rgl's picture", name), {
    ref <- file.path(classic_ref_dir, paste0(name, ".png"))
    expect(file.exists(ref), sprintf(
      "no reference %s: run Rscript tools/classic-references.R --only=%s", ref, name))
    skip_if_not(file.exists(ref))
    if (any(grepl("require(sm", readLines(classic_scripts()[[name]]), fixed = TRUE))) {
      skip_if_not_installed("sm")
    }
    result <- classic_render(name)
    expect(is.null(result$error), sprintf("%s stopped with an error: %s", name,
                                          paste(result$error, collapse = " ")))
    expect(file.exists(result$png), sprintf("%s left no device to snapshot", name))
    if (name %in% names(classic_known_differences)) {
      cmp <- compare_with_reference(result$png, ref)
      expect(cmp$verdict == "differ", sprintf(
        "%s now looks like rgl's picture (%s): take it off classic_known_differences",
        name, format_comparison(cmp)))
    } else if (file.exists(result$png)) {
      expect_like_reference(result$png, ref, paste0(name, ".png"))
    }
    # sm (bivar) must not have brought rgl in: rgl and rglvtk never share a process.
    expect_false("rgl" %in% loadedNamespaces())
  })
}

test_that("the comparison accepts rgl's harmless variants and rejects its broken ones", {
  for (v in names(classic_variants())) {
    spec <- classic_variants()[[v]]
    file <- file.path(classic_ref_dir, "variants", paste0(v, ".png"))
    ref <- file.path(classic_ref_dir, paste0(spec$script, ".png"))
    expect(file.exists(file) && file.exists(ref),
           sprintf("variant %s or its reference is missing: run tools/classic-references.R", v))
    if (!file.exists(file) || !file.exists(ref)) next
    cmp <- compare_with_reference(file, ref)
    wanted <- if (spec$expect == "accept") "match" else "differ"
    expect(cmp$verdict == wanted, sprintf(
      "variant %s (%s) should be judged \"%s\" against %s but is: %s", v, spec$why, wanted,
      spec$script, format_comparison(cmp)))
  }
})

test_that("the comparison rejects rglvtk's own pictures when a shape is left out, moved or unlit", {
  rejects <- Filter(function(s) s$expect == "reject" && !isTRUE(s$rgl_only), classic_variants())
  for (v in names(rejects)) {
    spec <- rejects[[v]]
    base <- classic_render(spec$script)
    if (!is.null(base$error) || !file.exists(base$png)) {
      # Judged by the script's own test; its picture is no baseline here.
      next
    }
    broken <- render_classic(spec$script, spec$perturb)
    # A perturbation that changes nothing in rglvtk (the points' colour set to rglvtk's
    # default) leaves nothing to judge.
    if (identical(png::readPNG(broken$png), png::readPNG(base$png))) next
    cmp <- compare_with_reference(broken$png, base$png)
    expect(cmp$verdict == "differ", sprintf(
      "rglvtk's %s (%s) is judged the same as its unperturbed picture: %s", v, spec$why,
      format_comparison(cmp)))
  }
  # And rendering the same script twice is judged the same.
  again <- render_classic("primitives")
  expect_identical(compare_with_reference(again$png, classic_render("primitives")$png)$verdict,
                   "match")
})
