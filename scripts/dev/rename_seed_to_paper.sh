#!/usr/bin/env bash
# Rename the paper's trajectory (Feng et al. 2024, section 4: its via points,
# its step) from "seed" to "paper" (issue 15, item 8). Random-number seeds,
# automatic-differentiation seeds (StrutSeed), fuzz seed corpora and the file
# names under ../shared/seeds keep their names.
#
# Re-runnable: every pattern matches only the old spelling, so running it
# again (e.g. after merging a branch that added call sites) changes only what
# is new. Run from anywhere inside the repository:
#   scripts/dev/rename_seed_to_paper.sh
# Lines marked "old spelling" (the errors that name the old values) are kept.
# What it cannot decide (a bare "seed" that may be a random seed) is fixed by
# hand; `git grep -niw seed` afterwards lists what is left to read.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
self=scripts/dev/rename_seed_to_paper.sh

# The example's folder (git mv keeps its history).
if [ -d examples/seed_section4 ]; then git mv examples/seed_section4 examples/paper_section4; fi

# Text files under version control, minus this script.
mapfile -t files < <(git ls-files | grep -v -x "$self" | grep -v -e '^fuzz/' -e '^tests/data/gait/' | while read -r f; do
  [ -f "$f" ] && grep -Iq . "$f" 2>/dev/null && grep -qi 'seed' "$f" && echo "$f"; done)
[ "${#files[@]}" -eq 0 ] && exit 0

# 1. Identifiers (C++, Python, CMake, test names) that mean the paper.
perl -pi -e '
  next if /old spelling/;  # the errors that name the old values keep them
  s/\bseed_section4/paper_section4/g;
  s/\bfast_seed_swing_step\b/fast_paper_swing_step/g;
  s/\bseed_swing_step\b/paper_swing_step/g;
  s/\bseed_swing_via_points\b/paper_swing_via_points/g;
  s/\bseed_step_over_obstacle\b/paper_step_over_obstacle/g;
  s/\bkSeed(SampleCount|StepDuration|StepLength|ViaTimes|ViaHeights)\b/kPaper$1/g;
  s/\bSEED_SAMPLE_COUNT\b/PAPER_SAMPLE_COUNT/g;
  s/\bSeedSwingStep/PaperSwingStep/g;
  s/\bFastSeedStep/FastPaperStep/g;
  s/\bSeedStep\b/PaperStep/g;
  s/TheSeedsOwnViaPoints/ThePapersOwnViaPoints/g;
  s/BeatTheSeedsViaPoints/BeatThePapersViaPoints/g;
  s/AndSeedEquations/AndPaperEquations/g;
  s/IsSeedEquation/IsPaperEquation/g;
  s/OfTheSeedScaleSpline/OfThePaperScaleSpline/g;
  s/\bSeedReference\b/ReferenceRun/g;
  s/\bseed_reference\b/reference_runs/g;
  s/\bseed_files\b/reference_files/g;
  s/\bseed_file\b/reference_file/g;
  s/\bseed_energy\b/paper_energy/g;
  s/\bcli_forces_seed_step\b/cli_forces_paper_step/g;
  s/\b(p\d+)_seed\b/$1_paper/g;
  s/\b(study|csv|test)_seed\b/$1_paper/g;
  s/\btest_seed_/test_paper_/g;
  s/\bfast_seed\b/fast_paper/g;
' "${files[@]}"

# 2. User-facing values: the trajectory names, the study reference label.
perl -pi -e '
  next if /old spelling/;  # the errors that name the old values keep them
  s/\bfast-seed\b/fast-paper/g;
  s/--trajectory seed\b/--trajectory paper/g;
  s/--run seed\b/--run paper/g;
  s/--holdout seed\b/--holdout paper/g;
  s/\bseed\|fast-paper/paper|fast-paper/g;
' "${files[@]}"

# 3. Prose: "the seed" as the source paper or its step.
perl -pi -e '
  next if /old spelling/;  # the errors that name the old values keep them
  s/\b[Ss]eed paper\x27s\b/paper\x27s/g;
  s/\bthe seed paper\b/the paper/g;
  s/\bThe seed paper\b/The paper/g;
  s/\bSeed swing step\b/The paper\x27s swing step/g;
  s/\bseed swing step\b/paper swing step/g;
  s/\bfast seed\b/fast paper/g;
  s/\bthe seed\x27s\b/the paper\x27s/g;
  s/\bThe seed\x27s\b/The paper\x27s/g;
  s/\bseed\x27s\b/paper\x27s/g;
  s/\bseed (steps?|path|energy|exact|via points|section 4|[Ff]igs?\.?|eqs?\.?|equations?|notation|trajectory|reference|motion)\b/paper $1/g;
  s/\bSeed (eqs?\.?|equations?|[Ff]igs?\.?|section 4)/Paper $1/g;
  s/\bSeed-like\b/Paper-like/g;
  s/\b([Tt])he seed (gives|does not|uses|writes|calls|has|is|defines|reports|measures|takes|states|assumes)\b/$1he paper $2/g;
  s/\(cf\. seed /(cf. paper /g;
  s/\b([Tt])he seed (says|validates|did|took|\(\xc2\xa7)/$1he paper $2/g;
  s/\bas (in )?the seed\b/as $1the paper/g;
' "${files[@]}"
