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
--       output folder). '#' lines of the CSV are shown as a note under the table.
--
--   ```{.figures}
--   figures/00-start.png: ch00_hello_grid --headless --steps 0 --png {out}
--   ```
--       is the page's list of figure commands; book/build.sh has already run them. Here it is
--       shown as the commands a reader can type to make the same pictures.
--
--   window: figures/00-window.png: ch00_hello_grid --steps 5 --screenshot {out}
--       (a line of that block starting `window:`) is run by book/build.sh in a window on a
--       virtual display (xvfb-run): for --screenshot, which writes the window, panel included.
--
--   ![caption](figures/00-start.png)   ![caption](diagrams/stencil.svg)
--       must exist in the output folder: a picture nothing made stops the build. The diagrams
--       are book/diagrams/*.svg, which book/build.sh copies there.
--
--   [the validation notes](reference/validation.md)
--       a link to a source file that is a page of the book (a chapter, an exercise README, a
--       reference note: BOOK_PAGES) is pointed at that page; any other local link must name a
--       file of the built book, or the build stops.
--
-- book/build.sh sets the environment: BOOK_ROOT (the source tree), BOOK_OUT (the folder being
-- written), BOOK_BIN_SHOWN and BOOK_OUT_SHOWN (how those folders are named for the reader),
-- BOOK_PAGES (lines `SOURCE=PAGE.html`, SOURCE relative to BOOK_ROOT).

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

local function csv_table(block)
  local file = block.attributes.file
  if not file then fail("a csv-table needs file=\"...\"") end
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
  if #rows == 0 then fail("table file '" .. file .. "' has no rows") end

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
    for k, col in ipairs(picked) do cells[k] = { pandoc.Plain({ pandoc.Str(show(row[col], digits)) }) } end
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
-- The figure commands, shown as a reader would type them

local function figures(block)
  local commands = {}
  for line in (block.text .. "\n"):gmatch("(.-)\n") do
    if line:find("%S") and not line:match("^%s*#") then
      line = line:gsub("^%s*window%s*:", "")  -- a reader with a display types it as it is
      local file, command = line:match("^%s*([^:%s]+)%s*:%s*(.+)$")
      if not file then fail("figure line '" .. line .. "' is not `OUTPUT: program args`") end
      command = command:gsub("{out}", out_shown .. "/" .. file)
      commands[#commands + 1] = bin_shown .. "/" .. trim(command)
    end
  end
  local intro = pandoc.Plain({ pandoc.Str("The figures and data of this page were made by these commands, run from the repository root by "),
                               pandoc.Code("./course book"), pandoc.Str(":") })
  return pandoc.Div({ intro, pandoc.CodeBlock(table.concat(commands, "\n"), pandoc.Attr("", { "bash" })) },
                    pandoc.Attr("", { "made-by" }))
end

------------------------------------------------------------------------------------------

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

local built_page = {}  -- source file (relative to root) -> page
for line in (os.getenv("BOOK_PAGES") or ""):gmatch("[^\n]+") do
  local source, html = line:match("^(.*)=([^=]+)$")
  if source then built_page[source] = html end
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
