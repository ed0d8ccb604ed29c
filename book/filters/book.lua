-- The book's pandoc filter (pandoc 2.17 runs Lua filters itself). It makes the pages out of
-- the real course instead of copies of it, and refuses to build a page that would lie:
--
--   ```{.glsl include="shaders/00_hello_grid/diffusion_stencil.glsl" region="diffusion-stencil"}
--   ```
--       becomes the lines between `// [listing diffusion-stencil]` and `// [/listing]` in that
--       file (markers dropped, common indentation removed), captioned with the file's name.
--       A missing file or region stops the build, naming it.
--
--   Exercises: the book never prints an exercise's answer openly. The manifest
--   exercises/exercises.toml says, for each exercise, the reference file it stands in for
--   (`reference`), the stub the learner edits (`file`) and, optionally, other listing regions
--   that print the same code (`covers = ["path#region", ...]`, e.g. sampleBilinear in
--   shaders/lib/sampling.glsl, which exercise 01.1 asks the reader to write). A listing is
--   COVERED by an exercise when
--     (a) its file is the exercise's reference file (any region of it, or the file whole), or
--     (b) its "file#region" is one of the exercise's `covers` (or it is the whole of a file
--         that holds one of them).
--   A covered listing of kind (a) is shown as the stub's region of the same name (the stub marks
--   the part the learner writes with the same `// [listing NAME]` markers), followed by the
--   reference inside a collapsed `<details class="solution"><summary>Solution ...</summary>`
--   that this filter adds. A covered listing of kind (b) has no stub to show: the page must put
--   it inside a solution block itself,
--       ::: solution
--       ```{.glsl include="shaders/lib/sampling.glsl" region="bilinear"}
--       ```
--       :::
--   which this filter turns into the same collapsed `<details>` (inside one, listings are shown
--   as they are). Besides, an exercise's ANSWER LINES — the code lines of its reference file
--   that its stub does not have, compared without spaces and comments, ignoring lines of fewer
--   than 12 characters such as `}` — may not appear in any code the page shows outside a
--   solution: another file's listing, a code block typed into the page, or inline code. (The
--   lines of `covers` regions are not answer lines: a CPU twin shares loops and declarations
--   with every other twin; those regions are refused whole instead.) The build FAILS, naming
--   the page, the file, the region and the exercise, when a covered listing stands outside a
--   solution with no stub region to stand for it, or when an answer line shows openly.
--
--   ```{.csv-table file="bench/00.csv" caption="..." columns="a,b" steps="0,100"}
--   ```
--       becomes a table of that CSV (written by a benchmark or a figure command into the
--       output folder). '#' lines of the CSV are shown as a note under the table. images="col":
--       that column's cells are the paths of pictures (each must exist, as below), shown as them.
--
--   ```{.figures}
--   figures/00-start.png: ch00_hello_grid --headless --steps 0 --png {out}
--   ```
--       is the page's list of figure commands; book/build.sh has already run them. Here it is
--       shown as the commands a reader can type to make the same pictures.
--
--   data/03-describe.txt: ch03_one_pass_smoke --headless --describe > {out}
--       (a line of that block ending `> {out}`) writes what the program prints into the file,
--       for an output block (below); a line ending `2> {out}` writes its messages instead (the
--       status lines a headless run prints on stderr as it starts).
--
--   ```{.output file="data/03-describe.txt"}
--   ```
--       becomes that file as the program printed it, under the command that printed it (the
--       page's figure line for the file): a listing of a program's output that cannot drift
--       from the program. A file no figure line of the page prints stops the build.
--       `lines="1"` or `lines="2-3"` shows only those lines of it (counted from 1): the one status
--       line the prose is about; a range beyond the file's end stops the build.
--
--   window: figures/00-window.png: ch00_hello_grid --steps 5 --screenshot {out}
--       (a line of that block starting `window:`) is run by book/build.sh in a window on a
--       virtual display (xvfb-run): for --screenshot, which writes the window, panel included.
--
--   ![caption](figures/00-start.png)   ![caption](diagrams/stencil.svg)
--       must exist in the output folder: a picture nothing made stops the build. The diagrams
--       are book/diagrams/*.svg, which book/build.sh copies there.
--
--   ```{.adds}
--   ```
--       just under a chapter page's title, becomes the box "what this chapter adds": the
--       chapters it builds on (those its library chNN links), its code, shaders and scenes (all
--       of chapters/NN_name/ and shaders/NN_name/ is its own), and the passes of its default
--       scene, the effects and the parameters that none of the chapters before it has, with the
--       parameters whose value or range it changes. The chapter is the page's NN (another with
--       chapter="NN"). book/build.sh gathered the data into BOOK_ADDS: NN.build (CMake's lists,
--       build/chapters/NN_name/adds.txt), NN.params (--list-params), NN.describe (--describe);
--       any of them missing, for the chapter or one it builds on, stops the build.
--
--   [the validation notes](reference/validation.md)
--       a link to a source file that is a page of the book (a chapter, an exercise README, a
--       reference note: BOOK_PAGES) is pointed at that page; any other local link must name a
--       file of the built book, or the build stops.
--
-- book/build.sh sets the environment: BOOK_ROOT (the source tree), BOOK_OUT (the folder being
-- written), BOOK_BIN_SHOWN and BOOK_OUT_SHOWN (how those folders are named for the reader),
-- BOOK_PAGES (lines `SOURCE=PAGE.html`, SOURCE relative to BOOK_ROOT), BOOK_ADDS (the boxes' data).

local root = os.getenv("BOOK_ROOT") or "."
local out = os.getenv("BOOK_OUT") or "."
local bin_shown = os.getenv("BOOK_BIN_SHOWN") or "build/bin"
local out_shown = os.getenv("BOOK_OUT_SHOWN") or "build/book"

local function page()
  local file = (PANDOC_STATE.input_files or {})[1] or "(page)"
  if file:sub(1, #root + 1) == root .. "/" then file = file:sub(#root + 2) end
  return file
end

-- Every failure goes through here, so the message always says which page asked for what.
-- (A plain message and exit code 1: a Lua error() would add pandoc's stack trace.)
local function fail(message)
  io.stderr:write("book: " .. page() .. ": " .. message .. "\n")
  os.exit(1)
end

local function read_lines(path)
  local f = io.open(path, "r")
  if not f then return nil end
  local lines = {}
  for line in f:lines() do lines[#lines + 1] = line end
  f:close()
  return lines
end

local function exists(path)
  local f = io.open(path, "r")
  if f then f:close() end
  return f ~= nil
end

local built_page = {}  -- source file (relative to root) -> page
for line in (os.getenv("BOOK_PAGES") or ""):gmatch("[^\n]+") do
  local source, html = line:match("^(.*)=([^=]+)$")
  if source then built_page[source] = html end
end

local function trim(s) return (s:gsub("^%s+", ""):gsub("%s+$", "")) end

local function split(s, sep)
  local parts = {}
  for piece in (s .. sep):gmatch("(.-)" .. sep) do parts[#parts + 1] = trim(piece) end
  return parts
end

------------------------------------------------------------------------------------------
-- Listings

-- The exercises of exercises/exercises.toml, read with just enough TOML for its simple keys:
-- `key = "value"` lines and the `covers = ["a", "b"]` list of each [[exercise]]; the multi-line
-- strings (the hints) are skipped.
local function load_exercises()
  local lines = read_lines(root .. "/exercises/exercises.toml")
  if not lines then return {} end  -- a course without exercises
  local list, current, in_string, in_covers = {}, nil, false, false
  for _, line in ipairs(lines) do
    local _, quotes = line:gsub('"""', "")
    if not in_string then
      if line:match("^%s*%[%[exercise%]%]") then
        current = { covers = {} }
        list[#list + 1] = current
      elseif current and quotes == 0 then
        local key, value = line:match('^%s*([%w_]+)%s*=%s*"([^"]*)"%s*$')
        if key then current[key] = value end
        if line:match("^%s*covers%s*=%s*%[") then in_covers = true end
      end
      if in_covers then  -- the list may go on over several lines, up to its `]`
        for item in line:gsub("^%s*covers%s*=", ""):gmatch('"([^"]*)"') do current.covers[#current.covers + 1] = item end
        if line:find("]", 1, true) then in_covers = false end
      end
    end
    if quotes % 2 == 1 then in_string = not in_string end
  end
  return list
end

local exercises = load_exercises()

-- The exercise that covers a listing of `path` (region `name`, or nil for the whole file), and
-- how: "reference" (kind a) or "covers" (kind b, with the `covers` entry).
local function covering(path, name)
  for _, x in ipairs(exercises) do
    if x.reference == path then return x, "reference" end
    for _, c in ipairs(x.covers) do
      local covered_path, covered_name = c:match("^(.-)#(.+)$")
      if covered_path == path and (name == nil or name == covered_name) then return x, "covers", c end
    end
  end
  return nil
end

local language_of = { glsl = "glsl", frag = "glsl", vert = "glsl", comp = "glsl", geom = "glsl",
                      cpp = "cpp", h = "cpp", hpp = "cpp", toml = "toml", sh = "bash", txt = "" }

-- A marker line: `// [listing NAME]` or `// [/listing]` (any comment style before it).
local function marker(line)
  local name = line:match("%[listing%s+([^%]]+)%]")
  if name then return "start", trim(name) end
  if line:find("[/listing]", 1, true) then return "end" end
  return nil
end

-- The lines of region `name` of `path`, their first and last line numbers in the file.
local function region_lines(path, lines, name)
  local first, last
  for n, line in ipairs(lines) do
    local kind, found = marker(line)
    if kind == "start" and found == name then
      if first then fail("region '" .. name .. "' is marked twice in " .. path .. " (lines " .. first - 1 .. " and " .. n .. ")") end
      first = n + 1
    elseif kind == "end" and first and not last then
      last = n - 1
    end
  end
  if not first then
    local names = {}
    for _, line in ipairs(lines) do
      local kind, found = marker(line)
      if kind == "start" then names[#names + 1] = found end
    end
    fail("no region '" .. name .. "' in " .. path .. " (it has: " ..
         (#names > 0 and table.concat(names, ", ") or "no listing regions") .. ")")
  end
  if not last then fail("region '" .. name .. "' in " .. path .. " has no closing `[/listing]`") end
  local body = {}
  for n = first, last do
    -- Markers of other regions that overlap this one are not code: leave them out.
    if not marker(lines[n]) then body[#body + 1] = lines[n] end
  end
  if #body == 0 then fail("region '" .. name .. "' in " .. path .. " is empty") end
  return body, first, last
end

-- Removes the indentation every non-blank line shares (a region cut from inside a function).
local function dedent(lines)
  local common
  for _, line in ipairs(lines) do
    if line:find("%S") then
      local indent = #line:match("^ *")
      if not common or indent < common then common = indent end
    end
  end
  local result = {}
  for k, line in ipairs(lines) do result[k] = line:sub((common or 0) + 1) end
  return result
end

-- The lines a listing of `path` shows: region `name`, or the whole file without its markers.
local function listing_lines(path, name)
  local lines = read_lines(root .. "/" .. path)
  if not lines then fail("listing file '" .. path .. "' not found (looked in " .. root .. "/" .. path .. ")") end
  if name then return region_lines(path, lines, name) end
  local body = {}
  for _, line in ipairs(lines) do
    if not marker(line) then body[#body + 1] = line end
  end
  return body, 1, #lines
end

local function has_region(path, name)
  for _, line in ipairs(read_lines(root .. "/" .. path) or {}) do
    local kind, found = marker(line)
    if kind == "start" and found == name then return true end
  end
  return false
end

-- A captioned listing of `path` (region `name`), its code block classed like `block`.
local function listing_of(block, path, name, note)
  local body, first, last = listing_lines(path, name)
  local classes = {}
  for _, c in ipairs(block.classes) do classes[#classes + 1] = c end
  if #classes == 0 then
    local language = language_of[path:match("%.([%w]+)$") or ""]
    if language and language ~= "" then classes[1] = language end
  end
  local code = pandoc.CodeBlock(table.concat(dedent(body), "\n"), pandoc.Attr("", classes))
  local caption = { pandoc.Code(path), pandoc.Str(", lines " .. first .. "–" .. last) }
  if note then caption[#caption + 1] = pandoc.Str(note) end
  return pandoc.Div({ pandoc.Div({ pandoc.Plain(caption) }, pandoc.Attr("", { "listing-caption" })), code },
                    pandoc.Attr(block.identifier, { "listing" })), body
end

------------------------------------------------------------------------------------------
-- Answers stay hidden

-- A line of code as it is compared: no comment, no spaces.
local function squeeze(line)
  return (line:gsub("//.*$", ""):gsub("%s+", ""))
end

-- Every exercise's answer lines (see the top of this file), squeezed, with where each comes from.
local answer_lines = {}
do
  for _, x in ipairs(exercises) do
    local function add(line, source)
      local code = squeeze(line)
      if #code >= 12 and not code:match("^/%*") and not code:match("^%*") then
        answer_lines[#answer_lines + 1] = { code = code, line = trim(line), source = source, exercise = x }
      end
    end
    if x.reference and x.file then
      local in_stub = {}
      for _, line in ipairs(read_lines(root .. "/" .. x.file) or {}) do in_stub[squeeze(line)] = true end
      for _, line in ipairs(read_lines(root .. "/" .. x.reference) or {}) do
        if not in_stub[squeeze(line)] and not marker(line) then add(line, x.reference) end
      end
    end
    for _, c in ipairs(x.covers) do
      local path, name = c:match("^(.-)#(.+)$")
      local lines = path and read_lines(root .. "/" .. path)
      if not lines then
        fail("exercises/exercises.toml: exercise " .. (x.id or "?") .. " covers '" .. c .. "', which is not an existing \"path#region\"")
      end
      region_lines(path, lines, name)  -- fails when the region is not there
    end
  end
end

-- Fails when `text`, code the page shows outside a solution, holds an exercise's answer line.
local function refuse_answers(text, where)
  local lines = {}
  for line in (text .. "\n"):gmatch("(.-)\n") do lines[#lines + 1] = squeeze(line) end
  for _, a in ipairs(answer_lines) do
    local found = false
    for _, line in ipairs(lines) do
      if line:find(a.code, 1, true) then found = true; break end
    end
    if found then
      fail(where .. " shows the answer of exercise " .. a.exercise.id .. " (" .. a.exercise.title .. ") openly: `" .. a.line ..
           "` is from " .. a.source .. ". Put it inside a `::: solution` block, or show the stub " .. a.exercise.file)
    end
  end
end

local function solution(blocks, summary)
  local out = { pandoc.RawBlock("html", '<details class="solution">\n<summary>' .. summary .. "</summary>") }
  for _, b in ipairs(blocks) do out[#out + 1] = b end
  out[#out + 1] = pandoc.RawBlock("html", "</details>")
  return out
end

local function listing(block)
  local path = block.attributes.include
  local name = block.attributes.region
  local where = "the listing of " .. path .. (name and (" region '" .. name .. "'") or "")
  local x, how, entry = covering(path, name)
  if not x then
    local shown, body = listing_of(block, path, name)
    refuse_answers(table.concat(body, "\n"), where)
    return shown
  end
  if how == "covers" then
    fail(where .. " holds the answer of exercise " .. x.id .. " (" .. x.title .. "; exercises/exercises.toml lists " .. entry .. " under `covers`)" ..
         " and stands outside a solution: put it inside a `::: solution` block")
  end
  local reference = listing_of(block, path, name)  -- first, so that a missing region is named as such
  if name and not has_region(x.file, name) then
    fail(where .. " is the answer of exercise " .. x.id .. " (" .. x.title .. "), and its stub " .. x.file ..
         " has no region '" .. name .. "' to show in its place: mark the part the learner writes with" ..
         " `// [listing " .. name .. "]` ... `// [/listing]` in the stub")
  end
  local stub = listing_of(block, x.file, name, " — exercise " .. x.id .. ": you write this part (./course check " .. x.chapter .. ")")
  stub.classes:insert("exercise-stub")
  local out = { stub }
  for _, b in ipairs(solution({ reference }, "Solution (exercise " .. x.id .. ")")) do out[#out + 1] = b end
  return out
end

------------------------------------------------------------------------------------------
-- Tables from CSV

-- One CSV line into cells; handles "quoted, cells" and "" inside them.
local function csv_cells(line)
  local cells, cell, quoted, k = {}, "", false, 1
  while k <= #line do
    local c = line:sub(k, k)
    if quoted then
      if c == '"' and line:sub(k + 1, k + 1) == '"' then cell = cell .. '"'; k = k + 1
      elseif c == '"' then quoted = false
      else cell = cell .. c end
    elseif c == '"' then quoted = true
    elseif c == "," then cells[#cells + 1] = cell; cell = ""
    else cell = cell .. c end
    k = k + 1
  end
  cells[#cells + 1] = cell
  return cells
end

local function is_number(s) return tonumber(s) ~= nil and s:match("^%s*[-+%d.]") ~= nil end

-- Integers as they are; other numbers to `digits` significant digits.
local function show(cell, digits)
  if is_number(cell) and cell:find("[.eE]") then
    return string.format("%." .. digits .. "g", tonumber(cell))
  end
  return cell
end

-- A CSV the book made (OUT/file): its comment lines, its header and its rows of cells.
local function read_csv(file)
  local lines = read_lines(out .. "/" .. file)
  if not lines then
    fail("table file '" .. file .. "' was not produced (looked for " .. out_shown .. "/" .. file ..
         "; a benchmark writes bench/NN.csv when " .. bin_shown .. "/benchNN_* is built)")
  end
  local notes, header, rows = {}, nil, {}
  for _, line in ipairs(lines) do
    if line:match("^#") then notes[#notes + 1] = trim(line:sub(2))
    elseif line:find("%S") then
      if not header then header = csv_cells(line) else rows[#rows + 1] = csv_cells(line) end
    end
  end
  if not header then fail("table file '" .. file .. "' has no header line") end
  return notes, header, rows
end

local function csv_table(block)
  local file = block.attributes.file
  if not file then fail("a csv-table needs file=\"...\"") end
  local notes, header, rows = read_csv(file)

  -- columns="a,b": those columns, in that order; every name must exist.
  local index = {}
  for k, name in ipairs(header) do index[name] = k end
  local picked = {}
  if block.attributes.columns then
    for _, name in ipairs(split(block.attributes.columns, ",")) do
      if not index[name] then fail("table file '" .. file .. "' has no column '" .. name .. "' (it has: " .. table.concat(header, ", ") .. ")") end
      picked[#picked + 1] = index[name]
    end
  else
    for k = 1, #header do picked[k] = k end
  end

  -- steps="0,100": only the rows whose `step` column is one of these.
  if block.attributes.steps then
    if not index.step then fail("steps=\"...\" needs a 'step' column in '" .. file .. "'") end
    local wanted = {}
    for _, s in ipairs(split(block.attributes.steps, ",")) do wanted[s] = true end
    local kept = {}
    for _, row in ipairs(rows) do
      if wanted[trim(row[index.step] or "")] then kept[#kept + 1] = row; wanted[trim(row[index.step])] = nil end
    end
    local missing = {}
    for s in pairs(wanted) do missing[#missing + 1] = s end
    if #missing > 0 then fail("table file '" .. file .. "' has no row for step " .. table.concat(missing, ", ")) end
    rows = kept
  end
  -- where="column=value": only the rows whose `column` holds `value` (the atlas's rows of one chapter).
  if block.attributes.where then
    local column, value = block.attributes.where:match("^([^=]+)=(.*)$")
    if not column or not index[column] then fail("where=\"" .. block.attributes.where .. "\" names no column of '" .. file .. "'") end
    local kept = {}
    for _, row in ipairs(rows) do
      if trim(row[index[column]] or "") == value then kept[#kept + 1] = row end
    end
    rows = kept
  end
  if #rows == 0 then fail("table file '" .. file .. "' has no rows" .. (block.attributes.where and (" where " .. block.attributes.where) or "")) end

  local digits = tonumber(block.attributes.digits or "4")
  local aligns, widths, head, body = {}, {}, {}, {}
  for k, col in ipairs(picked) do
    local numeric = is_number(rows[1][col] or "")
    aligns[k] = numeric and pandoc.AlignRight or pandoc.AlignLeft
    widths[k] = 0
    head[k] = { pandoc.Plain({ pandoc.Code(header[col]) }) }
  end
  for r, row in ipairs(rows) do
    if #row ~= #header then fail("table file '" .. file .. "': row " .. r .. " has " .. #row .. " cells, the header " .. #header) end
    local cells = {}
    for k, col in ipairs(picked) do
      if header[col] == block.attributes.images then  -- images="column": its cells are pictures' paths
        local image = pandoc.Image({}, row[col])
        Image(image)
        cells[k] = { pandoc.Plain({ image }) }
      else
        cells[k] = { pandoc.Plain({ pandoc.Str(show(row[col], digits)) }) }
      end
    end
    body[r] = cells
  end
  local caption = {}
  if block.attributes.caption then caption = pandoc.read(block.attributes.caption, "markdown").blocks[1].content end
  local tbl = pandoc.utils.from_simple_table(pandoc.SimpleTable(caption, aligns, widths, head, body))
  local parts = { tbl }
  if #notes > 0 then
    local note = { pandoc.Str("From "), pandoc.Code(out_shown .. "/" .. file), pandoc.Str(": " .. table.concat(notes, " · ")) }
    parts[2] = pandoc.Div({ pandoc.Plain(note) }, pandoc.Attr("", { "table-note" }))
  end
  return pandoc.Div(parts, pandoc.Attr(block.identifier, { "csv-table" }))
end

------------------------------------------------------------------------------------------
-- Numbers in the prose, from the data: a page never types a measured figure, it names it.
--   {bench:NN:CONFIG:COLUMN}     bench/NN.csv, the row whose `config` is CONFIG
--   {csv:FILE:KEY=VALUE:COLUMN}  OUT/FILE (e.g. data/05-dam-r0.05.csv), the row whose KEY is
--                                VALUE (numbers compared as numbers); KEY=VALUE&KEY2=VALUE2 for
--                                the row that has both
--   {fig:NN:NAME}                data/NN-figures.csv (written by the page's derive line, from
--                                the other CSVs), the row whose `figure` is NAME, its `value`
-- The value is shown as the tables show it (3 significant digits). A missing file, row or
-- column stops the build, naming the reference.

local kProseDigits = 3

-- A figure as the prose prints it: like the tables, but 1.98e-09 as 1.98×10⁻⁹.
local kSuperscript = { ["-"] = "⁻", ["0"] = "⁰", ["1"] = "¹", ["2"] = "²", ["3"] = "³", ["4"] = "⁴",
                       ["5"] = "⁵", ["6"] = "⁶", ["7"] = "⁷", ["8"] = "⁸", ["9"] = "⁹" }
local function prose_number(cell)
  local text = show(cell, kProseDigits)
  local mantissa, exponent = text:match("^(-?[%d.]+)e([-+]%d+)$")
  if not mantissa then return text end
  exponent = tostring(tonumber(exponent))
  return (mantissa == "1" and "" or mantissa .. "×") .. "10" .. exponent:gsub(".", kSuperscript)
end

local function figure_value(reference)
  local kind, rest = reference:match("^(%a+):(.+)$")
  local file, key, wanted, column
  if kind == "bench" then
    local nn
    nn, wanted, column = rest:match("^(%d%d):([^:]+):([^:]+)$")
    if not nn then fail("figure {" .. reference .. "}: write it {bench:NN:CONFIG:COLUMN}") end
    file, key, wanted = "bench/" .. nn .. ".csv", { "config" }, { wanted }
  elseif kind == "csv" then
    local conditions
    file, conditions, column = rest:match("^([^:]+):([^:]+=[^:]+):([^:]+)$")
    if not file then fail("figure {" .. reference .. "}: write it {csv:FILE:KEY=VALUE[&KEY=VALUE...]:COLUMN}") end
    key, wanted = {}, {}
    for k, v in conditions:gmatch("([^&=]+)=([^&]+)") do key[#key + 1], wanted[#wanted + 1] = k, v end
  elseif kind == "fig" then
    local nn
    nn, wanted = rest:match("^(%d%d):([^:]+)$")
    if not nn then fail("figure {" .. reference .. "}: write it {fig:NN:NAME}") end
    file, key, wanted, column = "data/" .. nn .. "-figures.csv", { "figure" }, { wanted }, "value"
  else
    fail("figure {" .. reference .. "}: unknown kind '" .. tostring(kind) .. "' (bench, csv or fig)")
  end
  local _, header, rows = read_csv(file)
  local index = {}
  for k, name in ipairs(header) do index[name] = k end
  local names = { column }
  for _, k in ipairs(key) do names[#names + 1] = k end
  for _, name in ipairs(names) do
    if not index[name] then fail("figure {" .. reference .. "}: " .. file .. " has no column '" .. name .. "' (it has: " .. table.concat(header, ", ") .. ")") end
  end
  local function same(cell, value)
    return cell == value or (is_number(cell) and is_number(value) and tonumber(cell) == tonumber(value))
  end
  for _, row in ipairs(rows) do
    local all = true
    for k = 1, #key do all = all and same(row[index[key[k]]] or "", wanted[k]) end
    if all then
      local value = row[index[column]] or ""
      if value == "" then fail("figure {" .. reference .. "}: the row's " .. column .. " is empty") end
      return prose_number(value)
    end
  end
  local wanted_text = {}
  for k = 1, #key do wanted_text[k] = key[k] .. " is " .. wanted[k] end
  fail("figure {" .. reference .. "}: " .. file .. " has no row whose " .. table.concat(wanted_text, " and "))
end

function Str(el)
  if not el.text:find("{%a+:") then return nil end
  local text = el.text:gsub("{(%a+:[^{}%s]+)}", figure_value)
  return pandoc.Str(text)
end

------------------------------------------------------------------------------------------
-- The figure commands, shown as a reader would type them

-- A command longer than a line of the page, broken before an option (` --`, ` -e`) with a
-- shell continuation, so that it reads without a scroll bar and still pastes as one command.
local kCommandWidth = 96
local function wrapped(command)
  if #command <= kCommandWidth then return command end
  local lines, line = {}, ""
  for word in command:gmatch("%S+") do
    local starts_option = word:match("^%-") ~= nil
    if line ~= "" and #line + 1 + #word > kCommandWidth - 2 and starts_option then
      lines[#lines + 1] = line .. " \\"
      line = "    " .. word
    else
      line = line == "" and word or line .. " " .. word
    end
  end
  lines[#lines + 1] = line
  return table.concat(lines, "\n")
end

-- The line that draws a plot, as book/build.sh runs it (from the repository root).
local function plot_command(svg, script)
  return "gnuplot -e \"bench='" .. out_shown .. "/bench'; data='" .. out_shown .. "/data'; measured='" .. out_shown ..
         "/measured'; out='" .. out_shown .. "/" .. svg .. "'\" book/plots/style.gp " .. script
end

-- The page's benchmark, when the page reads its CSV (a table or a plot of bench/NN.csv).
local function bench_command(page_text, nn)
  if not nn or not page_text:find("bench/" .. nn .. "[^/]*%.csv") then return nil end
  return bin_shown .. "/bench" .. nn .. "_* --quick --out " .. out_shown .. "/bench"
end

-- The line that computes a page's derived figures, as book/build.sh runs it.
local function derive_command(csv, script)
  return "python3 " .. script .. " --data " .. out_shown .. "/data --bench " .. out_shown .. "/bench --measured " ..
         out_shown .. "/measured --out " .. out_shown .. "/" .. csv
end

local function figures(block)
  local commands, plots = {}, {}
  for line in (block.text .. "\n"):gmatch("(.-)\n") do
    if line:find("%S") and not line:match("^%s*#") then
      line = line:gsub("^%s*window%s*:", "")  -- a reader with a display types it as it is
      local svg, script = line:match("^%s*plot%s*:%s*([^:%s]+)%s*:%s*(%S+)%s*$")
      local derived, derive_script = line:match("^%s*derive%s*:%s*([^:%s]+)%s*:%s*(%S+)%s*$")
      if svg then
        plots[#plots + 1] = wrapped(plot_command(svg, script))
      elseif derived then
        plots[#plots + 1] = wrapped(derive_command(derived, derive_script))
      else
        local file, command = line:match("^%s*([^:%s]+)%s*:%s*(.+)$")
        if not file then fail("figure line '" .. line .. "' is not `OUTPUT: program args`") end
        command = command:gsub("{out}", out_shown .. "/" .. file)
        commands[#commands + 1] = wrapped(bin_shown .. "/" .. trim(command))
      end
    end
  end
  local source = table.concat(read_lines((PANDOC_STATE.input_files or {})[1] or "") or {}, "\n")
  local bench = bench_command(source, page():match("([0-9][0-9])%-[^/]*%.md$"))
  if bench then commands[#commands + 1] = "# the chapter's benchmark, quick (its CSV feeds the tables and plots)\n" .. bench end
  if #plots > 0 then
    commands[#commands + 1] = "# then the figures the text cites and the plots, from the CSVs above"
    for _, p in ipairs(plots) do commands[#commands + 1] = p end
  end
  local intro = pandoc.Plain({ pandoc.Str("The figures and data of this page were made by these commands, run from the repository root by "),
                               pandoc.Code("./course book"), pandoc.Str(":") })
  return pandoc.Div({ intro, pandoc.CodeBlock(table.concat(commands, "\n"), pandoc.Attr("", { "bash" })) },
                    pandoc.Attr("", { "made-by" }))
end

-- A program's output as the page shows it: `$ command`, then what it printed into `file`.
local function output(block)
  local file = block.attributes.file
  if not file then fail("an output block needs file=\"...\" (a file a figure line writes with `> {out}`)") end
  local command
  local source = read_lines((PANDOC_STATE.input_files or {})[1] or "") or {}
  local inside = false
  for _, line in ipairs(source) do
    if line:match("^```+ *{ *%.figures *} *$") then inside = true
    elseif inside and line:match("^```+ *$") then inside = false
    elseif inside then
      local written, printed = line:match("^%s*([^:%s]+)%s*:%s*(.-)%s*(2?>)%s*{out}%s*$")
      if written == file then command = printed end  -- a reader sees both streams in the terminal
    end
  end
  if not command then
    fail("output block: no line of the page's ```{.figures} block prints '" .. file .. "' (`" .. file .. ": program args > {out}`)")
  end
  local lines = read_lines(out .. "/" .. file)
  if not lines then fail("output block: '" .. file .. "' was not produced (looked for " .. out_shown .. "/" .. file .. ")") end
  local wanted = block.attributes.lines
  if wanted then
    local first, last = wanted:match("^(%d+)%-(%d+)$")
    if not first then first = wanted:match("^(%d+)$"); last = first end
    first, last = tonumber(first), tonumber(last)
    if not first or first < 1 or last < first or last > #lines then
      fail("output block: lines=\"" .. wanted .. "\" is not a range of " .. file .. "'s " .. #lines .. " lines")
    end
    lines = { table.unpack(lines, first, last) }
  end
  local text = "$ " .. wrapped(bin_shown .. "/" .. trim(command)) .. "\n" .. table.concat(lines, "\n")
  return pandoc.CodeBlock(text, pandoc.Attr(block.identifier, { "program-output" }))
end

------------------------------------------------------------------------------------------
-- The box "what this chapter adds"

local adds_dir = os.getenv("BOOK_ADDS") or (out .. "/.adds")

-- Parameters, as `--list-params` prints them: a line per parameter,
--   name (type) = value  default D  range R unit  [rebuilds]  [effect: switches E on or off]
-- (or `[effect E's parameter]`), then its help indented. `value` is what the chapter runs with
-- (its default scene's), `range` is kept with its unit.
local function parse_params(lines)
  local list = {}
  for _, line in ipairs(lines) do
    local name, rest = line:match("^(%S+) %b() = (.*)$")
    if name then
      list[#list + 1] = {
        name = name,
        value = rest:match("^(.-)  default ") or rest,
        range = rest:match("  range (.-)  %[") or rest:match("  range (.-)%s*$") or "",
        switches = rest:match("%[effect: switches (%S+) on or off%]"),
        effect = rest:match("%[effect (%S+)'s parameter%]"),
        help = "",
      }
    elseif list[#list] and line:match("^%s") then
      list[#list].help = trim(list[#list].help .. " " .. line)
    end
  end
  return list
end

-- Passes and effects, as `--describe` prints them: a numbered line per pass (the effect that
-- adds it in parentheses after two spaces), then `effects running: a, b` and `effects off: c`.
local function parse_describe(lines)
  local passes, running, off = {}, {}, {}
  for _, line in ipairs(lines) do
    local pass = line:match("^%s+%d+%.%s+(.-)%s*$")
    local list, names = nil, line:match("^effects running: (.*)$")
    if names then list = running else names = line:match("^effects off: (.*)$"); list = off end
    if pass then
      local name, by = pass:match("^(.-)  +%((.-)%)$")
      passes[#passes + 1] = { name = name or pass, by = by }
    elseif names and names ~= "(none)" then
      for _, effect in ipairs(split(names, ",")) do list[#list + 1] = effect end
    end
  end
  return passes, running, off
end

-- A chapter's data (book/build.sh gathered it into BOOK_ADDS): CMake's lists (NN.build, lines
-- `key value...`) and what its program printed (NN.params, NN.describe). Missing data fails.
local chapter_data = {}
local function adds_data(nn)
  if chapter_data[nn] then return chapter_data[nn] end
  local missing = "no data for the box of what chapter " .. nn .. " adds: "
  local build = read_lines(adds_dir .. "/" .. nn .. ".build")
  if not build then
    fail(missing .. "the build has no chapters/" .. nn .. "_*/adds.txt (chapters/CMakeLists.txt writes one for each chapter" ..
         " folder with a library ch" .. nn .. "; configure and build first: ./course build)")
  end
  local d = {}
  for _, line in ipairs(build) do
    local key, values = line:match("^(%S+)%s*(.*)$")
    if key then d[key] = split(values, " ") end
    if d[key] and d[key][1] == "" then d[key] = {} end
  end
  local program = (d.program or {})[1] or ("ch" .. nn .. "_*")
  for _, query in ipairs({ "params", "describe" }) do
    d[query] = read_lines(adds_dir .. "/" .. nn .. "." .. query)
    if not d[query] then
      fail(missing .. bin_shown .. "/" .. program .. " answered no --" .. (query == "params" and "list-params" or "describe") ..
           " (is it built? ./course build)")
    end
  end
  d.nn, d.name = nn, (d.chapter or {})[1] or nn
  d.params = parse_params(d.params)
  d.passes, d.running, d.off = parse_describe(d.describe)
  chapter_data[nn] = d
  return d
end

-- The chapters `d` builds on, nearest first: those its library links, then theirs, each once.
local function ancestors(d)
  local list, seen, k = {}, { [d.nn] = true }, 0
  local queue = { d }
  while k < #queue do
    k = k + 1
    for _, nn in ipairs(queue[k].builds_on or {}) do
      if not seen[nn] then
        seen[nn] = true
        list[#list + 1] = adds_data(nn)
        queue[#queue + 1] = list[#list]
      end
    end
  end
  return list
end

-- `items` as inlines, each made by `show`, separated by commas (or `separator`).
local function joined(items, show, separator)
  local inlines = {}
  for k, item in ipairs(items) do
    if k > 1 then inlines[#inlines + 1] = pandoc.Str(separator or ", ") end
    for _, x in ipairs(show(item)) do inlines[#inlines + 1] = x end
  end
  return inlines
end
local function code(text) return { pandoc.Code(text) } end

-- The page of chapter `nn` (a link to it, titled as it is), or its folder's name when the book
-- being built has no such page.
local function chapter_link(d)
  for source, html in pairs(built_page) do
    if html:match("^" .. d.nn .. "%-.*%.html$") then
      local path = source:sub(1, 1) == "/" and source or (root .. "/" .. source)
      for _, line in ipairs(read_lines(path) or {}) do
        local title = line:match('^title: *"?(.-)"? *$')
        if title then return { pandoc.Link({ pandoc.Str(title) }, html) } end
      end
    end
  end
  return code(d.name)
end

local function adds(block)
  local nn = block.attributes.chapter or page():match("([^/]*)$"):match("^(%d%d)%-")
  if not nn then fail("a ```{.adds} block on a page that is not NN-name.md must say which chapter: {.adds chapter=\"NN\"}") end
  local d = adds_data(nn)
  local before = ancestors(d)
  local rows = {}
  local function row(term, inlines) rows[#rows + 1] = { { pandoc.Str(term) }, { { pandoc.Plain(inlines) } } } end

  -- Builds on: the chapters its library links.
  if #(d.builds_on or {}) == 0 then
    row("Builds on", { pandoc.Str("nothing: the course starts here") })
  else
    local direct = {}
    for _, x in ipairs(before) do
      for _, parent in ipairs(d.builds_on) do if x.nn == parent then direct[#direct + 1] = x end end
    end
    local inlines = joined(direct, chapter_link)
    local linked = {}
    for _, parent in ipairs(d.builds_on) do linked[#linked + 1] = "ch" .. parent end
    for _, x in ipairs({ pandoc.Str(" (its library links "), pandoc.Code(table.concat(linked, " ")), pandoc.Str(")") }) do inlines[#inlines + 1] = x end
    row("Builds on", inlines)
  end

  -- Files: everything in its folders is its own.
  local folder = "chapters/" .. d.name .. "/"
  local files = { pandoc.Code(folder), pandoc.Str(": ") }
  -- "library `ch05` (a.cpp, b.cpp)": a target (the first word of its line) and its sources.
  local function add_files(label, entry)
    if not entry or #entry == 0 then return end
    if #files > 2 then files[#files + 1] = pandoc.Str("; ") end
    files[#files + 1] = pandoc.Str(label .. " ")
    local names = { table.unpack(entry) }
    if label ~= "headers" then
      files[#files + 1] = pandoc.Code(table.remove(names, 1))
      files[#files + 1] = pandoc.Str(" (")
    end
    for _, x in ipairs(joined(names, code)) do files[#files + 1] = x end
    if label ~= "headers" then files[#files + 1] = pandoc.Str(")") end
  end
  add_files("library", d.library)
  add_files("program", d.program)
  add_files("benchmark", d.benchmark)
  add_files("headers", d.headers)
  row("Code", files)
  if #(d.shaders or {}) > 0 then
    local shaders = { pandoc.Code("shaders/" .. d.name .. "/"), pandoc.Str(": ") }
    for _, x in ipairs(joined(d.shaders, code)) do shaders[#shaders + 1] = x end
    row("Shaders", shaders)
  end
  if #(d.scenes or {}) > 0 then
    local scenes = {}
    for _, s in ipairs(d.scenes) do scenes[#scenes + 1] = (s:gsub("^scenes/", "")) end
    local inlines = { pandoc.Code(folder .. "scenes/"), pandoc.Str(": ") }
    for _, x in ipairs(joined(scenes, code)) do inlines[#inlines + 1] = x end
    row("Scenes", inlines)
  end

  -- Passes of the default scene that none of the chapters before it has.
  local known = {}
  for _, x in ipairs(before) do for _, p in ipairs(x.passes) do known[p.name] = true end end
  local passes = {}
  for _, p in ipairs(d.passes) do if not known[p.name] then passes[#passes + 1] = p end end
  local pass_inlines = joined(passes, function(p)
    local shown = { pandoc.Str(p.name) }
    if p.by then shown[2] = pandoc.Span({ pandoc.Str(" (" .. p.by .. ")") }, pandoc.Attr("", { "by" })) end
    return shown
  end)
  if #passes == 0 then pass_inlines = { pandoc.Str("none new: its default scene runs passes of the chapters before it") } end
  row("Passes (default scene)", pass_inlines)

  -- Effects it declares that no chapter before it has, each with its parameters.
  local function parameter(p) return { pandoc.Code(p.name, pandoc.Attr("", {}, { { "title", p.help } })) } end
  local known_effects, listed_effects = {}, {}
  for _, x in ipairs(before) do
    for _, e in ipairs(x.running) do known_effects[e] = true end
    for _, e in ipairs(x.off) do known_effects[e] = true end
  end
  local function effect_row(term, list)
    local new = {}
    for _, e in ipairs(list) do if not known_effects[e] then new[#new + 1] = e end end
    if #new == 0 then return end
    for _, e in ipairs(new) do listed_effects[e] = true end
    row(term, joined(new, function(e)
      local shown = { pandoc.Strong({ pandoc.Str(e) }) }
      local own = {}
      for _, p in ipairs(d.params) do if p.effect == e then own[#own + 1] = p end end
      if #own > 0 then
        shown[#shown + 1] = pandoc.Str(" (")
        for _, x in ipairs(joined(own, parameter)) do shown[#shown + 1] = x end
        shown[#shown + 1] = pandoc.Str(")")
      end
      return shown
    end))
  end
  effect_row("Effects", d.running)
  effect_row("Effects, off by default", d.off)

  -- Parameters: the new ones (a new effect's are with it above), and those whose value in its
  -- default scene or whose range differs from the nearest chapter before it that has them.
  local earlier = {}
  for _, x in ipairs(before) do
    for _, p in ipairs(x.params) do if not earlier[p.name] then earlier[p.name] = p end end
  end
  local new, changed = {}, {}
  for _, p in ipairs(d.params) do
    local e = earlier[p.name]
    if not e then
      if not listed_effects[p.effect or p.switches or ""] then new[#new + 1] = p end
    elseif e.value ~= p.value or e.range ~= p.range then
      changed[#changed + 1] = { p = p, was = e }
    end
  end
  if #new > 0 then
    row("Parameters", joined(new, parameter))
  end
  if #changed > 0 then
    row("Parameters changed", joined(changed, function(c)
      local shown = { pandoc.Code(c.p.name), pandoc.Str(" ") }
      if c.was.value ~= c.p.value then shown[#shown + 1] = pandoc.Str(c.was.value .. " → " .. c.p.value) end
      if c.was.range ~= c.p.range then
        if c.was.value ~= c.p.value then shown[#shown + 1] = pandoc.Str(", ") end
        shown[#shown + 1] = pandoc.Str("range " .. c.was.range .. " → " .. c.p.range)
      end
      return shown
    end, "; "))
  end

  local program = d.program[1]
  local names = {}
  for _, x in ipairs(before) do names[#names + 1] = x.nn end
  local source = { pandoc.Str("From the build: "), pandoc.Code("chapters/CMakeLists.txt"), pandoc.Str("'s lists, "),
                   pandoc.Code(program .. " --list-params"), pandoc.Str(" and "), pandoc.Code(program .. " --describe"),
                   pandoc.Str(" (its default scene)") }
  if #names > 0 then source[#source + 1] = pandoc.Str(", less what chapters " .. table.concat(names, ", ") .. " have") end
  source[#source + 1] = pandoc.Str(".")
  local title = (nn == page():match("([^/]*)$"):sub(1, 2)) and "What this chapter adds" or ("What chapter " .. nn .. " adds")
  return pandoc.Div({ pandoc.Div({ pandoc.Plain({ pandoc.Str(title) }) }, pandoc.Attr("", { "adds-title" })),
                      pandoc.DefinitionList(rows),
                      pandoc.Div({ pandoc.Plain(source) }, pandoc.Attr("", { "adds-source" })) },
                    pandoc.Attr(block.identifier, { "adds" }))
end

------------------------------------------------------------------------------------------

------------------------------------------------------------------------------------------
-- The gallery

--   ```{.gallery}
--   ```
--       (book/gallery.md) becomes the entries of the table gallery.toml beside the page, as
--       book/gallery.py writes them (a heading, the picture, what it shows, the paper's figure),
--       then the commands that made the pictures, like a ```{.figures} block's. book/build.sh
--       ran the rows' commands as the page's figure lines; a picture, link or table missing stops
--       the build as anywhere else.
local function gallery(block)
  local source = (PANDOC_STATE.input_files or {})[1] or "."
  local dir = source:match("^(.*)/[^/]*$") or "."
  local table_file = dir .. "/gallery.toml"
  local script = root .. "/book/gallery.py"
  local ok, markdown = pcall(pandoc.pipe, "python3", { script, "page", table_file }, "")
  if not ok then fail("gallery block: book/gallery.py page " .. table_file .. " failed: " .. tostring(markdown)) end
  local ok_lines, lines = pcall(pandoc.pipe, "python3", { script, "figures", table_file }, "")
  if not ok_lines then fail("gallery block: book/gallery.py figures " .. table_file .. " failed") end
  local figure_lines = {}
  for line in lines:gmatch("[^\n]+") do figure_lines[#figure_lines + 1] = line:match("^[^\t]*\t(.*)$") or line end
  local blocks = pandoc.read(markdown, "markdown").blocks
  local checked = pandoc.walk_block(pandoc.Div(blocks), { Image = Image, Link = Link, Code = Code }).content
  checked[#checked + 1] = figures(pandoc.CodeBlock(table.concat(figure_lines, "\n")))
  return pandoc.Div(checked, pandoc.Attr("", { "gallery" }))
end

-- Top down, so that a solution block is seen before what it holds: what is inside one is shown
-- as it is (listings without a stub, no answer refused), and nothing inside is visited again.
traverse = "topdown"

-- Listings inside a `::: solution` block: the real file, as it is.
local inside_solution = {
  CodeBlock = function(block)
    if not block.attributes.include then return nil end
    local shown = listing_of(block, block.attributes.include, block.attributes.region)
    return shown
  end,
}

function Div(div)
  if not div.classes:includes("solution") then return nil end
  local content = pandoc.walk_block(pandoc.Div(div.content), inside_solution).content
  return solution(content, div.attributes.summary or "Solution"), false
end

function CodeBlock(block)
  if block.attributes.include then return listing(block), false end
  if block.classes:includes("csv-table") then return csv_table(block), false end
  if block.classes:includes("figures") then return figures(block), false end
  if block.classes:includes("output") then return output(block), false end
  if block.classes:includes("adds") then return adds(block), false end
  if block.classes:includes("gallery") then return gallery(block), false end
  if block.attributes.region then fail("a code block has region=\"" .. block.attributes.region .. "\" but no include=\"file\"") end
  refuse_answers(block.text, "a code block")
end

function Code(code)
  refuse_answers(code.text, "the inline code `" .. code.text .. "`")
end

function Image(image)
  local src = image.src
  -- The book is read offline and moved around whole: its pictures are its own files.
  if src:match("^%a[%w+.-]*:") or src:match("^/") then
    fail("image '" .. src .. "' must be a relative path inside the book (e.g. figures/NN-name.png)")
  end
  if not exists(out .. "/" .. src) then
    fail("image '" .. src .. "' does not exist (looked for " .. out_shown .. "/" .. src ..
         "); add a line for it to the page's ```{.figures} block")
  end
end

------------------------------------------------------------------------------------------
-- Links between pages

-- "a/b/../c/./d" -> "a/c/d"
local function normalize(path)
  local parts = {}
  for piece in path:gmatch("[^/]+") do
    if piece == ".." and #parts > 0 and parts[#parts] ~= ".." then parts[#parts] = nil
    elseif piece ~= "." then parts[#parts + 1] = piece end
  end
  return (path:sub(1, 1) == "/" and "/" or "") .. table.concat(parts, "/")
end


function Link(link)
  local target = link.target
  if target:match("^%a[%w+.-]*:") or target:sub(1, 1) == "#" then return nil end  -- web, mail, same page
  local path, anchor = target:match("^([^#]*)(.*)$")
  local dir = page():match("^(.*)/[^/]*$") or "."
  local source = normalize(dir .. "/" .. path)
  if built_page[source] then
    link.target = built_page[source] .. anchor
    return link
  end
  if exists(out .. "/" .. path) then return nil end  -- a file of the book (the index's links)
  fail("link to '" .. target .. "': " .. source .. " is not a page of the book, and " .. out_shown .. "/" .. path ..
       " does not exist")
end
