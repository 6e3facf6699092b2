#!/usr/bin/env bash
# Regenerate docs/cli.md from the commands' own --help (run through `make cli-docs`).
set -euo pipefail
cd "$(dirname "$0")/.."
prtkit=.venv/bin/prtkit
out=docs/cli.md
tmp=$(mktemp)
{
echo "# The \`prtkit\` command line"
echo
echo "Every command prints this help with \`--help\`. Errors in arguments or input files end with one line,"
echo "\`prtkit: error: ...\`, naming the file or option, and exit code 2; unexpected failures exit 1. Outputs are"
echo "written to a temporary file and renamed, so a failed command never leaves a half-written file. Long work"
echo "shows a progress bar on stderr (\`PRTKIT_PROGRESS=0\` hides it); \`PRTKIT_THREADS\` caps the worker threads."
echo
cat <<'DOC'

## Bad input, limits and interruption

- **Messages.** A mistake in an argument or an input file ends with exactly one line on stderr,
  `prtkit: error: ...`, naming the file (a scene file and the object in it, a mesh by its path) or the
  option (`--angle`, with its unit), and exit code 2. Numbers must be finite (`nan` and `inf` are refused).
  Anything else is a bug: one line ending in "please report it", exit code 1; `PRTKIT_DEBUG=1` shows the
  traceback instead.
- **Outputs.** Every output is checked when the command line is read, before any work: its folder (or the
  nearest existing parent; missing folders are created) must be a writable directory on a writable file
  system, and the output must not be a directory. Data is written to a temporary file beside the output,
  `.NAME.PID_XXXXXXXX.tmp.EXT`, and renamed onto it when complete; a write error (full disk, read-only file
  system, permission) names the output, and nothing is left behind. `export --web` builds the whole site in a
  temporary folder and renames it, so a failure leaves the previous site (or nothing) and a retry works.
  Replacing a file keeps its permission bits; writing to a symlink replaces the file it points to.
  Temporary files of that pattern left by a killed process (SIGKILL) are removed on the next write to the same
  folder, once the PID in their name is gone or they are older than 10 minutes; no other file is touched.
- **Memory.** Work whose estimated memory is above the limit is refused before it allocates, with the estimate
  and the limit: `bake` (per sample: every bounce part and the total, 3 channels, order² float32; `--texels WxH`
  counts every texel of the layout), `render` (`--width` × `--height` × `--spp`), built-in shapes
  (`divisions`), and `.prt`/`.prtc` files (the arrays' `.npy` headers are read first; an array claiming more
  bytes than the file stores is refused as corrupt). The limit is 75% of the physical memory (or of a smaller
  cgroup limit); `PRTKIT_MAX_MEMORY` (bytes, or with K, M, G, T) replaces it. The estimates leave out the
  interpreter, the libraries and the bake's hit store (which has its own budget, a quarter of the memory).
- **Images.** Probe and image readers read the pixel count from the header (.hdr, .exr, .pfm, .dds, PNG/JPEG)
  and refuse, before decoding, more than 67,108,864 pixels (8192 × 8192, all faces of a cube map together;
  768 MiB as float32 RGB). `PRTKIT_MAX_PIXELS` or `prtkit sh project --max-pixels N` changes the limit;
  downsample larger probes first (e.g. `oiiotool big.exr --resize 50% -o half.exr`).
- **Scene files.** Shape parameters are checked by type: sizes and radii are finite numbers > 0, `divisions`,
  `subdivisions` and `segments` are integers, `inward` is `true` or `false`. A JSON or TOML file nested too
  deeply to be a scene is refused.
- **Interruption.** Ctrl-C or SIGTERM stops a bake or render within a second (the thread pool drops the
  chunks that have not started and does not wait for the running ones), removes the temporary file, and exits
  with 130.
- **Large probes.** `prtkit sh project --downsample N` box-filters the probe by N (each pixel weighted by its
  solid angle, so the light's integral is kept) before projecting.

This page is generated from the commands' own help (`make cli-docs`).
DOC
for c in "" "demo" "sh" "sh project" "sh preview" "sh light" "bake" "render" "info" "compress" "view" "export" \
    "params translucency" "params wrinkles" "params render"; do
  echo; echo "## \`prtkit${c:+ $c}\`"; echo; echo '```text'
  # shellcheck disable=SC2086
  COLUMNS=110 $prtkit $c --help
  echo '```'
done
} > "$tmp"
mv "$tmp" "$out"
echo "wrote $out"
