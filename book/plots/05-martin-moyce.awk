# Martin & Moyce's dam-break front (T, Z) as CSV for the chapter 05 plots, read from the table
# under the heading "# The dam break: Martin & Moyce 1952" of book/reference/validation.md, so
# that the measurements are written down once.
BEGIN { FS = "|"; print "T,Z" }
/^# / { on = ($0 ~ /^# The dam break/) }
on && /^\| *[0-9]/ { gsub(/ /, ""); print $2 "," $3 }
