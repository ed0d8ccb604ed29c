#!/usr/bin/env bash
# Builds the book: one standalone HTML page per book/NN-name.md, an index, the figures and the
# tables, all made from the course itself so the text cannot drift from the code.
#
#   book/build.sh BUILD_DIR [--out DIR] [--pages DIR]
#
#   BUILD_DIR     the CMake build folder; its bin/ holds the chapter programs and benchmarks
#   --out DIR     where the book goes (default BUILD_DIR/book); replaced whole, or not at all
#   --pages DIR   where the pages are (default book/); the tests point it at broken fixtures
#
# In order: each page's ```{.figures} block is run (lines `OUTPUT: program args`, {out} standing
# for OUT/OUTPUT; a line ending `> {out}` writes what the program prints into OUTPUT, one ending
# `2> {out}` the messages it writes to stderr (a headless run's status lines), for a page's
# ```{.output} block; a line `window: OUTPUT: program args` runs the program in a window on a virtual
# display, under xvfb-run, for a --screenshot of the window), each chapter's benchmark benchNN_*
# runs in --quick mode into OUT/bench/, then the blocks' derive lines compute the figures the prose
# cites and their plot lines are drawn, then pandoc turns
# every page into HTML through book/filters/book.lua, which pulls in the listings and tables and
# fails on anything missing. Works offline: MathML, local CSS, local images. A page's ```{.adds}
# block, just under its title, is the box "what this chapter adds", made from the build's own
# lists and the chapter programs (step 4 below).
#
# A derive line `derive: data/NN-figures.csv: book/plots/NN-figures.py` runs
#   python3 book/plots/NN-figures.py --data OUT/data --bench OUT/bench --measured OUT/measured --out OUT/data/NN-figures.csv
# for the figures a page's prose names as {fig:NN:NAME} (book/plots/prose.py has the helpers).
# A plot line `plot: figures/NN-name.svg: book/plots/NN-name.gp` draws an SVG with gnuplot, once
# the figures and the benchmarks have written their CSVs:
#   gnuplot -e "bench='OUT/bench'; data='OUT/data'; measured='OUT/measured'; out='OUT/figures/NN-name.svg'" \
#           book/plots/style.gp book/plots/NN-name.gp
# style.gp sets the terminal, the output and the CSV format, so a script only plots (see its
# header). A script that fails, reads a file that is not there, names a column no header has,
# finds no valid point in a file, or writes no SVG stops the build, naming the page and line.
#
# The pages, in reading order (each with previous / contents / next links, all on the index):
#   book/NN-name.md                 -> NN-name.html        a chapter
#   exercises/NN_name/README.md     -> NN-exercises.html   that chapter's exercises
#   book/gallery.md                 -> gallery.html        the best picture of each chapter: its
#                                                          ```{.gallery} block is the table
#                                                          book/gallery.toml, whose rows are figure
#                                                          lines too (book/gallery.py)
#   book/reference/NAME.md          -> reference-NAME.html the reference notes the pages cite
# A Markdown link in a page names the *source* file ([notes](reference/validation.md)), so it
# also works when the sources are read on their own; the filter points it at the built page,
# and stops the build on a local link to anything that is neither a page nor a file of the book.
# The diagrams (book/diagrams/*.svg, checked in) are copied to OUT/diagrams/, and so are the
# measurements too long to make while the book builds (book/measured/*: a run of the course's own
# programs that takes minutes on llvmpipe, each file saying in book/measured/README.md which
# command made it) to OUT/measured/; a plot reads them as measured.'/name.csv'.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"

die() { echo "book: $*" >&2; exit "${code:-1}"; }
usage() { code=2 die "usage: book/build.sh BUILD_DIR [--out DIR] [--pages DIR]"; }

[ $# -ge 1 ] || usage
build="$(cd "$1" 2>/dev/null && pwd)" || code=2 die "no build folder '$1' (configure and build first: ./course build)"
shift
out="$build/book"
pages="$here"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) [ $# -ge 2 ] || usage; out="$2"; shift 2 ;;
    --pages) [ $# -ge 2 ] || usage; pages="$(cd "$2" 2>/dev/null && pwd)" || code=2 die "no pages folder '$2'"; shift 2 ;;
    *) usage ;;
  esac
done
command -v pandoc >/dev/null || die "pandoc is not installed (./course setup installs it)"
command -v gnuplot >/dev/null || die "gnuplot is not installed (./course setup installs it)"

mapfile -t chapter_files < <(find "$pages" -maxdepth 1 -name '[0-9][0-9]-*.md' | sort)
[ ${#chapter_files[@]} -gt 0 ] || die "no pages NN-name.md in $pages"
# Every page in reading order: each chapter followed by its exercises, then the reference notes.
page_files=()
for chapter in "${chapter_files[@]}"; do
  page_files+=("$chapter")
  nn="$(basename "$chapter" | cut -c1-2)"
  for readme in "$root"/exercises/"$nn"_*/README.md; do [ -f "$readme" ] && page_files+=("$readme"); done
done
# The gallery (gallery.md, its pictures from the table gallery.toml beside it) after the chapters.
[ -f "$pages/gallery.md" ] && page_files+=("$pages/gallery.md")
mapfile -t reference_files < <(find "$pages/reference" -maxdepth 1 -name '*.md' 2>/dev/null | sort)
page_files+=("${reference_files[@]}")

# Build into a fresh folder next to the destination and move it into place only when every
# page built: a failed build leaves the last good book untouched. The destination may hold
# other things (build/book/ is also CMake's folder for book/): only the entries listed in its
# .sf-book, the previous build's own, are ever replaced or removed.
mkdir -p "$(dirname "$out")"
out="$(cd "$(dirname "$out")" && pwd)/$(basename "$out")"
tmp="$out.tmp$$"
rm -rf "$tmp"
mkdir -p "$tmp/figures" "$tmp/bench" "$tmp/diagrams" "$tmp/measured"
cp "$here"/measured/*.png "$here"/measured/*.csv "$tmp/measured/"
trap 'rm -rf "$tmp"' EXIT
log="$tmp/.log"

# How the reader is shown the folders: relative to the repository root when inside it.
shown() { case "$1" in "$root"/*) echo "${1#"$root"/}" ;; *) echo "$1" ;; esac; }

# The chapter programs find shaders and scenes in this source tree.
export SF_ROOT="$root"

# 1. Figures (and data files) from the pages' ```{.figures} blocks, each line with its number
# in the page ("12<TAB>line") so that a message can point at it.
# A page with a ```{.gallery} block (gallery.md) has one more line a row of its table
# (gallery.toml beside it), which book/gallery.py writes, numbered by the row's line there.
figure_lines() {
  awk '/^```+ *\{ *\.figures *\} *$/ { inside = 1; next } inside && /^```+ *$/ { inside = 0; next } inside { print NR "\t" $0 }' "$1"
  if grep -qE '^```+ *\{ *\.gallery *\} *$' "$1"; then
    python3 "$here/gallery.py" figures "$(dirname "$1")/gallery.toml"
  fi
}
plots=()    # "PAGE<TAB>LINE<TAB>SVG<TAB>SCRIPT", drawn in step 3 once every CSV is written
derives=()  # "PAGE<TAB>LINE<TAB>CSV<TAB>SCRIPT", computed in step 3 before the plots
for page in "${page_files[@]}"; do
  if grep -qE '^```+ *\{ *\.gallery *\} *$' "$page"; then  # its table must read before its lines are run
    python3 "$here/gallery.py" figures "$(dirname "$page")/gallery.toml" >/dev/null ||
      die "$(basename "$page"): its table $(shown "$(dirname "$page")/gallery.toml") does not read (the message above)"
  fi
  while IFS=$'\t' read -r lineno line; do
    [[ "$line" =~ ^[[:space:]]*(#|$) ]] && continue
    at="$(basename "$page"), line $lineno"
    # `plot: SVG: SCRIPT`: drawn later, from the CSVs the figures and benchmarks write.
    if [[ "$line" =~ ^[[:space:]]*plot[[:space:]]*: ]]; then
      [[ "$line" =~ ^[[:space:]]*plot[[:space:]]*:[[:space:]]*([A-Za-z0-9_./-]+\.svg)[[:space:]]*:[[:space:]]*([A-Za-z0-9_./-]+\.gp)[[:space:]]*$ ]] ||
        die "$at: plot line '$line' is not 'plot: figures/NN-name.svg: book/plots/NN-name.gp'"
      svg="${BASH_REMATCH[1]}" script="${BASH_REMATCH[2]}"
      [[ "$svg" != *..* && "$script" != *..* && "$script" != /* ]] ||
        die "$at: plot '$svg' and its script '$script' must stay inside the book and the repository"
      [ -f "$root/$script" ] || die "$at: plot '$svg' needs the script $script, which does not exist"
      plots+=("$page"$'\t'"$lineno"$'\t'"$svg"$'\t'"$script")
      continue
    fi
    # `derive: data/NN-figures.csv: book/plots/NN-figures.py`: figures computed from the CSVs
    # the figures and benchmarks write (the numbers a page's prose cites as {fig:NN:NAME}).
    if [[ "$line" =~ ^[[:space:]]*derive[[:space:]]*: ]]; then
      [[ "$line" =~ ^[[:space:]]*derive[[:space:]]*:[[:space:]]*([A-Za-z0-9_./-]+\.csv)[[:space:]]*:[[:space:]]*([A-Za-z0-9_./-]+\.py)[[:space:]]*$ ]] ||
        die "$at: derive line '$line' is not 'derive: data/NN-figures.csv: book/plots/NN-figures.py'"
      csv="${BASH_REMATCH[1]}" script="${BASH_REMATCH[2]}"
      [[ "$csv" != *..* && "$script" != *..* && "$script" != /* ]] ||
        die "$at: derived '$csv' and its script '$script' must stay inside the book and the repository"
      [ -f "$root/$script" ] || die "$at: derived '$csv' needs the script $script, which does not exist"
      derives+=("$page"$'\t'"$lineno"$'\t'"$csv"$'\t'"$script")
      continue
    fi
    # `window: OUTPUT: program args`: the program needs a display (a window --screenshot).
    in_window=()
    if [[ "$line" =~ ^[[:space:]]*window[[:space:]]*:(.*)$ ]]; then
      line="${BASH_REMATCH[1]}"
      command -v xvfb-run >/dev/null || die "$at: window figures need xvfb-run (./course setup installs it)"
      # The screen as large as the window (1280x800), or its pixels could not be read back.
      in_window=(xvfb-run -a -s "-screen 0 1280x800x24")
    fi
    [[ "$line" =~ ^[[:space:]]*([A-Za-z0-9_./-]+)[[:space:]]*:[[:space:]]*(.+)$ ]] ||
      die "$at: figure line '$line' is not '[window:] OUTPUT: program args'"
    file="${BASH_REMATCH[1]}"
    read -r -a words <<<"${BASH_REMATCH[2]}"
    [[ "$file" != *..* ]] || die "$at: figure output '$file' must stay inside the book"
    program="$build/bin/${words[0]}"
    [ -x "$program" ] || die "$at: figure '$file' needs ${words[0]}, which is not built ($(shown "$program") missing)"
    args=("${words[@]:1}")
    # `... > {out}`: what the program prints is the file (a --describe listing a page shows);
    # its messages still go to the log.
    # `... 2> {out}`: its messages are (the status lines a headless run prints as it starts).
    printed=""
    messages=""
    if [ ${#args[@]} -ge 2 ] && [ "${args[-1]}" = "{out}" ] && [ "${args[-2]}" = ">" ]; then
      printed="$tmp/$file"
      args=("${args[@]:0:${#args[@]}-2}")
    elif [ ${#args[@]} -ge 2 ] && [ "${args[-1]}" = "{out}" ] && [ "${args[-2]}" = "2>" ]; then
      messages="$tmp/$file"
      args=("${args[@]:0:${#args[@]}-2}")
    fi
    args=("${args[@]//\{out\}/$tmp/$file}")
    mkdir -p "$(dirname "$tmp/$file")"
    if ! (cd "$root" && if [ -n "$printed" ]; then "${in_window[@]}" "$program" "${args[@]}" >"$printed" 2>"$log"
                        elif [ -n "$messages" ]; then "${in_window[@]}" "$program" "${args[@]}" >"$log" 2>"$messages"
                        else "${in_window[@]}" "$program" "${args[@]}" >"$log" 2>&1; fi); then
      [ -z "$messages" ] || cat "$messages" >&2
      cat "$log" >&2
      die "$at: the command for '$file' failed: ${words[*]}"
    fi
    [ -s "$tmp/$file" ] || die "$at: '${words[*]}' ran but did not write $file (did it use {out}?)"
  done < <(figure_lines "$page")
done

# 2. Each chapter's benchmark, quick, for the chapters that have a page.
for page in "${chapter_files[@]}"; do
  nn="$(basename "$page" | cut -c1-2)"
  for bench in "$build"/bin/bench"$nn"_*; do
    [ -x "$bench" ] || continue
    if ! (cd "$root" && "$bench" --quick --out "$tmp/bench") >"$log" 2>&1; then
      cat "$log" >&2
      die "benchmark $(basename "$bench") --quick failed"
    fi
  done
done

# 3. The derived figures, then the plots, now that every CSV they read is written. A derive
# script reads the data and writes a CSV `figure,value` (see book/plots/prose.py); one that
# fails or writes nothing stops the build.
for entry in "${derives[@]}"; do
  IFS=$'\t' read -r page lineno csv script <<<"$entry"
  at="$(basename "$page"), line $lineno"
  mkdir -p "$(dirname "$tmp/$csv")"
  if ! (cd "$root" && python3 "$script" --data "$tmp/data" --bench "$tmp/bench" --measured "$tmp/measured" --out "$tmp/$csv") >"$log" 2>&1; then
    cat "$log" >&2
    die "$at: the derive script $script for '$csv' failed (its message above)"
  fi
  [ -s "$tmp/$csv" ] || die "$at: the derive script $script ran but wrote nothing into $csv"
done
# The plots: gnuplot exits 0 when a file is missing
# from a plot that has other data, or a column name matches no header (it only warns): those
# warnings stop the build too, since the plot would silently lack its points.
plot_faults='Cannot find or open file|no column with header|Skipping data file with no valid points|No data in plot'
for entry in "${plots[@]}"; do
  IFS=$'\t' read -r page lineno svg script <<<"$entry"
  at="$(basename "$page"), line $lineno"
  mkdir -p "$(dirname "$tmp/$svg")"
  if ! (cd "$root" && gnuplot -e "bench='$tmp/bench'; data='$tmp/data'; measured='$tmp/measured'; out='$tmp/$svg'" \
          "$here/plots/style.gp" "$script") >"$log" 2>&1; then
    cat "$log" >&2
    die "$at: the plot script $script for '$svg' failed (gnuplot's message above)"
  fi
  if grep -Eq "$plot_faults" "$log"; then
    cat "$log" >&2
    die "$at: the plot script $script for '$svg' read something that is not there: $(grep -Em1 "$plot_faults" "$log")"
  fi
  [ -s "$tmp/$svg" ] && grep -q '<svg' "$tmp/$svg" ||
    die "$at: the plot script $script ran but drew no SVG into $svg (it must plot, and never set terminal or output)"
  if [ -s "$log" ]; then sed "s|^|book: $script: |" "$log" >&2; fi  # other warnings: shown, not fatal
done

# 4. The data of the boxes "what this chapter adds" (a page's ```{.adds} block, rendered by
# book/filters/book.lua), gathered when some page has one: for every chapter the build
# configured, CMake's lists of what it declares (build/chapters/NN_name/adds.txt, written by
# chapters/CMakeLists.txt) as OUT/.adds/NN.build, and what its program says of itself,
# --list-params as NN.params and the default scene's --describe as NN.describe. A chapter whose
# program is not built gets no .params or .describe; a page asking for its box then fails, naming
# the page and what is missing.
adds="$tmp/.adds"
mkdir -p "$adds"
if grep -qE '^```+ *\{ *\.adds( |\})' "${page_files[@]}"; then
  for listed in "$build"/chapters/[0-9][0-9]_*/adds.txt; do
    [ -f "$listed" ] || continue
    nn="$(basename "$(dirname "$listed")" | cut -c1-2)"
    cp "$listed" "$adds/$nn.build"
    name="$(sed -n 's/^program \([^ ]*\).*/\1/p' "$listed")"
    program="$build/bin/$name"
    [ -n "$name" ] && [ -x "$program" ] || continue
    for query in params describe; do
      flags=(--list-params)
      [ "$query" = describe ] && flags=(--headless --describe)
      if ! (cd "$root" && "$program" "${flags[@]}") >"$adds/$nn.$query" 2>"$log"; then
        cat "$log" >&2
        die "the box of what chapter $nn adds: $name ${flags[*]} failed"
      fi
    done
  done
fi
export BOOK_ADDS="$adds"

# 5. The pages, then the index that lists them.
cp "$here/style/book.css" "$tmp/book.css"
cp "$here"/diagrams/*.svg "$tmp/diagrams/"
# The title: the YAML header's, else the first level-1 heading (the exercise READMEs).
title_of() {
  local title
  title="$(sed -n 's/^title: *//p' "$1" | head -n 1 | sed 's/^"\(.*\)"$/\1/')"
  [ -n "$title" ] || title="$(sed -n 's/^# \+//p' "$1" | head -n 1)"
  echo "$title"
}
html_of() {
  case "$1" in
    */exercises/*/README.md) echo "$(basename "$(dirname "$1")" | cut -c1-2)-exercises.html" ;;
    */reference/*.md) echo "reference-$(basename "${1%.md}").html" ;;
    *) basename "${1%.md}.html" ;;
  esac
}
# The filter's map from source files (relative to the repository root, or absolute when
# outside it) to the pages they became, one `SOURCE=PAGE.html` a line.
book_pages=""
for page in "${page_files[@]}"; do book_pages+="$(shown "$page")=$(html_of "$page")"$'\n'; done
export BOOK_ROOT="$root" BOOK_OUT="$tmp" BOOK_BIN_SHOWN="$(shown "$build/bin")" BOOK_OUT_SHOWN="$(shown "$out")" BOOK_PAGES="$book_pages"
nav() {  # the links above and below a page: previous, contents, next
  local prev="$1" next="$2"
  echo '<nav class="pager">'
  [ -n "$prev" ] && echo "<a class=\"prev\" href=\"$(html_of "$prev")\">← $(title_of "$prev")</a>"
  echo '<a class="contents" href="index.html">Contents</a>'
  [ -n "$next" ] && echo "<a class=\"next\" href=\"$(html_of "$next")\">$(title_of "$next") →</a>"
  echo '</nav>'
}
pandoc_page() {  # pandoc_page IN OUT [pandoc options]
  local in="$1" to="$2"
  shift 2
  pandoc "$in" --from markdown --to html5 --standalone --mathml --css book.css \
    --lua-filter "$here/filters/book.lua" --metadata title-prefix="Simple Fluids" "$@" --output "$to"
}
for k in "${!page_files[@]}"; do
  page="${page_files[$k]}"
  [ -n "$(title_of "$page")" ] || die "$(basename "$page") has no 'title:' in its YAML header"
  prev=""; next=""
  [ "$k" -gt 0 ] && prev="${page_files[$((k - 1))]}"
  [ "$((k + 1))" -lt ${#page_files[@]} ] && next="${page_files[$((k + 1))]}"
  nav "$prev" "$next" >"$tmp/.nav.html"
  # A README's first heading is its title: shifted up, it becomes the page's.
  shift_headings=()
  [[ "$page" == */README.md ]] && shift_headings=(--shift-heading-level-by=-1)
  pandoc_page "$page" "$tmp/$(html_of "$page")" --toc --toc-depth 2 "${shift_headings[@]}" \
    --include-before-body "$tmp/.nav.html" --include-after-body "$tmp/.nav.html" ||
    die "$(shown "$page") did not build (the message above says why)"
done

{
  cat "$here/index.md"
  echo
  for page in "${page_files[@]}"; do
    case "$page" in
      */README.md) echo "    - [$(title_of "$page")]($(html_of "$page"))" ;;
      */reference/*) ;;
      */gallery.md) ;;  # listed under its own heading, below
      *) echo "- [$(title_of "$page")]($(html_of "$page"))" ;;
    esac
  done
  for page in "${page_files[@]}"; do
    [[ "$page" == */gallery.md ]] && printf '\n## Gallery\n\n- [%s](%s)\n' "$(title_of "$page")" "$(html_of "$page")"
  done
  if [ ${#reference_files[@]} -gt 0 ]; then
    printf '\n## Reference notes\n\n'
    for page in "${reference_files[@]}"; do echo "- [$(title_of "$page")]($(html_of "$page"))"; done
  fi
} >"$tmp/.index.md"
pandoc_page "$tmp/.index.md" "$tmp/index.html" || die "the index did not build"

rm -rf "$tmp"/.log "$tmp"/.nav.html "$tmp"/.index.md "$tmp"/.adds
mkdir -p "$out"
if [ -f "$out/.sf-book" ]; then
  while IFS= read -r entry; do
    [[ -n "$entry" && "$entry" != */* && "$entry" != .* ]] && rm -rf "${out:?}/$entry"
  done <"$out/.sf-book"
fi
(cd "$tmp" && ls -A) >"$tmp/.sf-book"
while IFS= read -r entry; do
  [ "$entry" = .sf-book ] && continue
  rm -rf "${out:?}/$entry"
  mv "$tmp/$entry" "$out/$entry"
done <"$tmp/.sf-book"
grep -vx '.sf-book' "$tmp/.sf-book" >"$out/.sf-book" || true
rm -rf "$tmp"
trap - EXIT
echo "book: $(shown "$out")/index.html (${#page_files[@]} pages, $(find "$out/figures" -type f | wc -l) figures, $(find "$out/diagrams" -type f | wc -l) diagrams)"
