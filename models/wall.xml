    <!-- the wall: body frame = wall-surface orientation (y = outward normal toward the UAV,
         z up), origin on the surface at floor level; the plate extends behind the surface -->
    <body name="wall" pos="{{wall_pos}}" quat="{{wall_quat}}">
      <geom name="wall" type="box" pos="0 {{wall_center_y}} {{wall_center_z}}"
            size="{{wall_half_size}}" material="wall_wood" contype="1" conaffinity="1"
            friction="{{mu}} 0.005 0.0001"/>
      <site name="wall_surface" pos="0 0 0" size="0.02"/>
    </body>
