#!/usr/bin/env bash
# scripts/assemble_results.py: a rerun experiment replaces its section and figures; the hand-written notes
# and the sections of experiments not rerun are carried over; a bad notes block leaves the file as it was.
# Usage: test_assemble_results.sh PCSD_BINARY DATA_DIR
source "$(dirname "$0")/lib.sh" "$@"
SCRIPT="$(dirname "$0")/../../scripts/assemble_results.py"
BEGIN="<!-- notes: written by hand, carried over by scripts/assemble_results.py -->"
mkdir -p "$T/docs/figures" "$T/exp/table1_fandisk" "$T/exp/outliers"
cat >"$T/docs/results.md" <<MD
# Results

old intro

$BEGIN

A hand-written note.

<!-- end of notes -->

## table1_fandisk

old table 1
![old](figures/table1_fandisk__gone.png)

## ablations

| ablation row | kept |

## my_sweep

a custom experiment, not rerun
MD
printf 'stale' >"$T/docs/figures/table1_fandisk__gone.png"
printf 'old figure' >"$T/docs/figures/ablations__a.png"
printf '# table1_fandisk\n\nnew table 1\n\n## fandisk\n' >"$T/exp/table1_fandisk/results.md"
printf 'png' >"$T/exp/table1_fandisk/mse.png"
printf '# outliers\n\nnew outliers\n' >"$T/exp/outliers/results.md"

/usr/bin/python3 "$SCRIPT" "$T/exp" "$T/docs" >"$T/out" 2>&1 || fail "exit code $?: $(cat "$T/out")"
R="$T/docs/results.md"
grep -qx "A hand-written note." "$R" || fail "the notes were dropped"
grep -qx "$BEGIN" "$R" || fail "the notes marker was dropped"
grep -qx "| ablation row | kept |" "$R" || fail "the ablations section (not rerun) was dropped"
grep -q "Kept from the previous version (not rerun for this one): \`ablations\`, \`my_sweep\`\." "$R" || fail "kept sections not listed"
grep -qx "a custom experiment, not rerun" "$R" || fail "the custom experiment's section (not rerun) was dropped"
grep -q "Not in this version .*\`noise_sweep\`, \`generalisation\`, \`tuned_baselines\`, \`real_scans\`\." "$R" || fail "missing sections not listed"
grep -q "old table 1" "$R" && fail "the rerun table1_fandisk section kept its old text"
grep -qx "new table 1" "$R" || fail "the rerun table1_fandisk section is missing"
grep -qx "### fandisk" "$R" || fail "headings not shifted one level down"
grep -qx "new outliers" "$R" || fail "the new outliers section is missing"
[ "$(grep -n '^## ' "$R" | cut -d: -f2 | tr '\n' ' ')" = "## table1_fandisk ## ablations ## outliers ## my_sweep " ] ||
  fail "sections out of order: $(grep '^## ' "$R" | tr '\n' ' ')"
[ "$(cat "$T/docs/figures/table1_fandisk__mse.png")" = png ] || fail "the new figure was not copied"
[ -e "$T/docs/figures/table1_fandisk__gone.png" ] && fail "the rerun experiment's old figure was kept"
[ -e "$T/docs/figures/ablations__a.png" ] || fail "the kept section's figure was removed"

# Assembling again from the same runs gives the same file.
cp "$R" "$T/first.md"
/usr/bin/python3 "$SCRIPT" "$T/exp" "$T/docs" >"$T/out" 2>&1 || fail "second run: exit code $?"
cmp -s "$R" "$T/first.md" || fail "a second assembly changed the file: $(diff "$T/first.md" "$R")"

# A notes marker without its end: one error line, non-zero exit, the file untouched.
printf '# Results\n\n%s\n\nunterminated\n' "$BEGIN" >"$R"
cp "$R" "$T/before.md"
if /usr/bin/python3 "$SCRIPT" "$T/exp" "$T/docs" >"$T/out" 2>"$T/err"; then fail "an unterminated notes block was accepted"; fi
[ "$(wc -l <"$T/err")" = 1 ] || fail "expected one error line: $(cat "$T/err")"
grep -q "results.md:3: notes marker without its end marker" "$T/err" || fail "error line: $(cat "$T/err")"
cmp -s "$R" "$T/before.md" || fail "a failed assembly changed results.md"
ls "$T/docs" | grep -q '\.tmp\.' && fail "a temporary file was left"
if /usr/bin/python3 "$SCRIPT" "$T/nothing" "$T/docs" >"$T/out" 2>"$T/err"; then fail "a missing experiments folder was accepted"; fi
grep -q "nothing: not a folder of experiment results" "$T/err" || fail "error line: $(cat "$T/err")"
finish assemble_results
