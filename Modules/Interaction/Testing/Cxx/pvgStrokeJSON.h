// SPDX-FileCopyrightText: Copyright (c) the PVG developers
// SPDX-License-Identifier: BSD-3-Clause
// Strokes in PVG's stroke JSON, drawn in a 600x600 window (shown at 300x300: scaled by 1/2).
#ifndef pvgStrokeJSON_h
#define pvgStrokeJSON_h

// An open stroke from left to right across the lower part: its inside (hatching) is below.
static const char OpenStrokeJSON[] =
  "{\"camera\":{\"position\":[0,0,3],\"focal_point\":[0,0,0],\"view_up\":[0,1,0],\"view_angle"
  "\":30,\"parallel_projection\":false,\"parallel_scale\":1,\"clipping_range\":[1,5],\"window"
  "_size\":[600,600]},\"points\":[[60,110.0],[80,113.9],[100,117.8],[120,121.5],[140,125.0],["
  "160,128.3],[180,131.2],[200,133.8],[220,136.0],[240,137.7],[260,139.0],[280,139.7],[300,14"
  "0.0],[320,139.7],[340,139.0],[360,137.7],[380,136.0],[400,133.8],[420,131.2],[440,128.3],["
  "460,125.0],[480,121.5],[500,117.8],[520,113.9],[540,110.0]],\"closed\":false}";

// A closed loop drawn counter-clockwise in the top-right corner: hatched on its inside all the
// same.
static const char CounterClockwiseLoopJSON[] =
  "{\"camera\":{\"position\":[0,0,3],\"focal_point\":[0,0,0],\"view_up\":[0,1,0],\"view_angle"
  "\":30,\"parallel_projection\":false,\"parallel_scale\":1,\"clipping_range\":[1,5],\"window"
  "_size\":[600,600]},\"points\":[[560.0,510.0],[559.2,518.7],[557.0,527.1],[553.3,535.0],[54"
  "8.3,542.1],[542.1,548.3],[535.0,553.3],[527.1,557.0],[518.7,559.2],[510.0,560.0],[501.3,55"
  "9.2],[492.9,557.0],[485.0,553.3],[477.9,548.3],[471.7,542.1],[466.7,535.0],[463.0,527.1],["
  "460.8,518.7],[460.0,510.0],[460.8,501.3],[463.0,492.9],[466.7,485.0],[471.7,477.9],[477.9,"
  "471.7],[485.0,466.7],[492.9,463.0],[501.3,460.8],[510.0,460.0],[518.7,460.8],[527.1,463.0]"
  ",[535.0,466.7],[542.1,471.7],[548.3,477.9],[553.3,485.0],[557.0,492.9]]}";

#endif
