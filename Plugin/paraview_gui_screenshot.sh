#!/bin/bash
# Takes Plugin/paraview-gui.png: the ParaView GUI under Xvfb, with the plugin auto-loaded from
# PV_PLUGIN_PATH, the pipeline of paraview_gui_demo.py and the Surface Tracker's panel (advanced
# properties shown). Needs xvfb, xdotool and ImageMagick's import. Run from the repository:
#   xvfb-run -a -s "-screen 0 1600x1000x24" Plugin/paraview_gui_screenshot.sh [build-dir]
# The mouse positions (dock splitters, the gear button) are those of ParaView 5.11 at 1600x1000.
set -eu
build="${1:-build}"
export PV_PLUGIN_PATH="$PWD/$build/lib/paraview-5.11/plugins/SurfaceTracking"
paraview --dr --script=Plugin/paraview_gui_demo.py &
pid=$!
sleep 15
window=$(xdotool search --name "^ParaView 5.11" | head -1)
xdotool windowmove "$window" 0 0 windowsize "$window" 1600 1000
sleep 3
drag() { # x0 y0 x1 y1: press, move in steps, release
  xdotool mousemove "$1" "$2"; sleep 0.5; xdotool mousedown 1; sleep 0.5
  for k in 1 2 3 4 5; do
    xdotool mousemove $(($1 + ($3 - $1) * k / 5)) $(($2 + ($4 - $2) * k / 5)); sleep 0.2
  done
  xdotool mouseup 1; sleep 1
}
drag 296 700 500 700 # widen the left dock
drag 250 435 250 262 # shorten the Pipeline Browser
xdotool mousemove 475 366 click 1 # the gear: advanced properties
xdotool mousemove 1500 980
sleep 6
import -window root Plugin/paraview-gui.png
kill "$pid"
wait "$pid" 2>/dev/null || true
