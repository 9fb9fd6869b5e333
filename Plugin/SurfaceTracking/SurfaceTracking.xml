<ServerManagerConfiguration>
  <!--
    Server-manager XML of the SurfaceTracking plugin: one proxy per class of the module
    SurfaceTracking::Filters (Filters/vtk*.h hold the meaning and defaults of every property;
    the Documentation here repeats them). Every proxy is in the "Surface Tracking" menu
    category; the tracker is also among ParaView's Temporal filters.
  -->
  <ProxyGroup name="sources">
    <!-- ================================================================== -->
    <SourceProxy class="vtkPaperSceneSource"
                 label="Paper Scene Source"
                 name="PaperSceneSource">
      <Documentation long_help="The moving particle scenes of the curvature-invariance paper, with exact rigid motion."
                     short_help="Moving metaball particles of the paper's scenes.">
        Produces, at the requested time, the particles of one of the test scenes of Section 4 of
        the 2013 paper on surface velocity by curvature invariance for mesh-based surface
        tracking: a polydata of particle centres (one vertex per particle) with point arrays
        "Radius" and "Weight". Feed it to Metaball Field for the paper's implicit field (its
        Eq. 13), then to Surface Tracker. Lengths are in units of Ball Radius; time is in
        revolutions (one per unit time). The time steps are k / Frames Per Revolution for
        k = 0 .. round(Frames Per Revolution * Revolutions).
      </Documentation>
      <IntVectorProperty command="SetScene"
                         default_values="1"
                         name="Scene"
                         number_of_elements="1">
        <EnumerationDomain name="enum">
          <Entry text="Translation" value="0" />
          <Entry text="Rotation" value="1" />
          <Entry text="Orbit" value="2" />
          <Entry text="Fused rotation" value="3" />
          <Entry text="Screw" value="4" />
        </EnumerationDomain>
        <Documentation>
          Which scene to produce. Default Rotation. Translation (paper Fig. 2): one ball,
          centre (-0.5, 0, 0) at t = 0, moving along +x at Translation Speed. Rotation (Fig. 6):
          three balls on the circle of radius Circle Radius in z = 0, turning about +z once per
          unit time. Orbit (Fig. 8): one ball at (Circle Radius, 0, 0) orbiting the z axis.
          Fused rotation: as Rotation on a circle of 0.8 Circle Radius, meant for the threshold
          0.8 at which the balls fuse into one blob. Screw: four unequal balls turning about z
          while moving along +z at 0.2 per unit time.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetBallRadius"
                            default_values="1.0"
                            name="BallRadius"
                            number_of_elements="1">
        <DoubleRangeDomain min="2.2250738585072014e-308" name="range" />
        <Documentation>
          The ball radius sigma, the unit of length of every scene: all particle radii,
          positions, Circle Radius and speeds scale with it. Positive. Default 1.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetCircleRadius"
                            default_values="0.5"
                            name="CircleRadius"
                            number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>
          Radius of the circle of Rotation and Orbit, in units of Ball Radius; Fused rotation
          uses 0.8 times it. Not negative. Default 0.5.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetTranslationSpeed"
                            default_values="0.5"
                            name="TranslationSpeed"
                            number_of_elements="1">
        <Documentation>
          Speed of the Translation ball along +x, in Ball Radius per unit time (negative: along
          -x). Default 0.5.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetFramesPerRevolution"
                         default_values="120"
                         name="FramesPerRevolution"
                         number_of_elements="1">
        <IntRangeDomain min="1" name="range" />
        <Documentation>
          Number of time steps per unit time (per revolution). At least 1. Default 120 (with
          fewer than about 120, trackers that difference between frames lose a lone orbiting
          ball).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetRevolutions"
                            default_values="3.0"
                            name="Revolutions"
                            number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>
          Length of the time range, in revolutions (unit times). Not negative. Default 3, the
          paper's Fig. 6 experiment.
        </Documentation>
      </DoubleVectorProperty>
      <!-- Shown (read-only) in the panel, and so also a Python attribute. -->
      <DoubleVectorProperty command="GetSuggestedThreshold"
                            information_only="1"
                            name="SuggestedThreshold"
                            panel_visibility="default">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The metaball threshold the current scene is meant for (for Metaball Field's
          Threshold): 0.8 for Fused rotation, 0.3 for every other scene.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty information_only="1"
                            name="TimestepValues">
        <TimeStepsInformationHelper />
        <Documentation>The scene's time steps.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty information_only="1"
                            name="TimeRange">
        <TimeRangeInformationHelper />
        <Documentation>The scene's time range.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Surface Tracking" />
      </Hints>
      <!-- End PaperSceneSource -->
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <!-- ================================================================== -->
    <SourceProxy class="vtkMetaballField"
                 label="Metaball Field"
                 name="MetaballField">
      <Documentation long_help="Sample the metaball field of a set of particles on a regular grid."
                     short_help="Metaball field of particles on an image grid.">
        Samples, on an image grid spanning Model Bounds with Sample Dimensions points, the
        implicit field f(x) = sum_i w_i (1 - r_i^2)^3 - T with r_i = |x - x_i| / sigma_i (a term
        with r_i &gt;= 1 is zero): x_i are the input points, sigma_i and w_i their "Radius" and
        "Weight" point arrays (or Default Radius and Default Weight), T the Threshold. The
        surface of the blob is f = 0; f is negative outside. The output point scalars are
        named "Metaball". Time passes through: each time step samples the particles of that
        time.
      </Documentation>
      <InputProperty command="SetInputConnection"
                     name="Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>
          The particles: a point set whose points are the particle centres, with optional
          one-component point arrays "Radius" and "Weight" (e.g. Paper Scene Source).
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty command="SetModelBounds"
                            default_values="0 0 0 0 0 0"
                            name="ModelBounds"
                            number_of_elements="6">
        <Documentation>
          The box (xmin, xmax, ymin, ymax, zmin, zmax) sampled by the output grid; its corners
          are grid points. An axis whose min is not below its max is automatic: the bounds of
          the particles' support (centre +- radius) over all time steps, plus Bounds Margin
          cells. Default (0, 0, 0, 0, 0, 0): automatic on every axis (the filter reads every
          time step of its input once to find them).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetBoundsMargin"
                            default_values="4"
                            name="BoundsMargin"
                            number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>
          Automatic bounds: grid cells added on each side of the particles' support (the
          tracker's derivative stencil reaches 3 cells). Default 4.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSampleSpacing"
                            default_values="0"
                            name="SampleSpacing"
                            number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>
          Grid spacing, the same on every axis; the number of points follows from the box and
          Sample Dimensions is ignored. Default 0: Sample Dimensions points per axis. For
          particles of radius r, a spacing of about r and a Default Radius of about 3r give one
          connected surface (Threshold about 0.4).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetSampleDimensions"
                         default_values="64 64 64"
                         name="SampleDimensions"
                         number_of_elements="3">
        <IntRangeDomain min="2 2 2" name="range" />
        <Documentation>
          The number of grid points along x, y and z when Sample Spacing is 0, each at least 2.
          Default (64, 64, 64).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetThreshold"
                            default_values="0.3"
                            name="Threshold"
                            number_of_elements="1">
        <Documentation>
          The threshold T subtracted from the sum of kernels: the surface is where the sum
          equals T. Default 0.3 (Paper Scene Source's Suggested Threshold gives a scene's
          value: 0.8 for Fused rotation).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetDefaultRadius"
                            default_values="1.0"
                            name="DefaultRadius"
                            number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>
          The effective radius sigma of a particle when the input has no "Radius" point array.
          Must be positive, or every particle is skipped. Default 1.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetDefaultWeight"
                            default_values="1.0"
                            name="DefaultWeight"
                            number_of_elements="1">
        <Documentation>
          The weight w of a particle when the input has no "Weight" point array. Default 1.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty information_only="1"
                            name="TimestepValues">
        <TimeStepsInformationHelper />
        <Documentation>The time steps, passed through from the input.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Surface Tracking" />
      </Hints>
      <!-- End MetaballField -->
    </SourceProxy>

    <!-- ================================================================== -->
    <SourceProxy class="vtkSurfaceTracker"
                 label="Surface Tracker"
                 name="SurfaceTracker">
      <Documentation long_help="Carry a triangle mesh through a time series of implicit fields by the surface's own motion, tangential part included."
                     short_help="Track a surface mesh through a time series of implicit fields.">
        Takes a time series of implicit fields f(x, t) (Input: image data with point scalars,
        normally with time steps) and optionally a triangle mesh of the surface f = Iso Value
        at the start time (Surface; when none is given the first frame is contoured). For each
        vertex it computes the surface velocity from the field alone (no velocity field is
        needed): the paper's six conditions (level set, total velocity, invariance of the
        Gaussian and mean curvature), each linear in v, solved as a weighted least-squares
        problem; then it advects the mesh from frame to frame (midpoint rule and Newton
        projection onto the next frame's surface) and fairs it. The output at time t is the mesh
        advected from Start Time through every frame up to t, with the same points and cells
        as the initial mesh (its arrays ride along) and the point arrays Velocity, NormalSpeed,
        Residual, Determinacy (sigma_min / sigma_max, in [0, 1]), SurfaceDistance,
        FairingDisplacement, Displacement and Status (0 tracked, 1 outside the grid,
        2 degenerate, 3 tangential velocity undetermined). A later time continues from the
        cached frame; an earlier time or any change restarts from Start Time, as does
        Reinitialize. Reference: "Surface velocity by curvature invariance for mesh-based
        surface tracking" (2013), extending J. Stam and R. Schmidt, "On the velocity of an
        implicit surface", ACM TOG 30(3), 2011.
      </Documentation>
      <InputProperty command="SetInputConnection"
                     name="Input"
                     port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain attribute_type="point"
                          name="input_array"
                          number_of_components="1" />
        <Documentation>
          The field time series: image data with point scalars f (e.g. Metaball Field), with
          time steps. Axis-aligned images only.
        </Documentation>
      </InputProperty>
      <InputProperty command="SetInputConnection"
                     name="Surface"
                     port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          Optional initial mesh: polydata of triangles on (or near: it is projected onto) the
          surface f = Iso Value at Start Time. Polygons and strips are triangulated; vertices
          and lines are dropped. Its point and cell arrays are carried along. Default none: the
          first frame is contoured at Iso Value.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>
      <StringVectorProperty animateable="0"
                            command="SetInputArrayToProcess"
                            element_types="0 0 0 0 2"
                            name="SelectInputScalars"
                            number_of_elements="5">
        <ArrayListDomain attribute_type="Scalars"
                         input_domain_name="input_array"
                         name="array_list">
          <RequiredProperties>
            <Property function="Input"
                      name="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point scalar array of Input that holds the field f. Default the active scalars
          (ParaView selects the first point scalar array).
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty command="SetIsoValue"
                            default_values="0.0"
                            name="IsoValue"
                            number_of_elements="1">
        <Documentation>
          The iso value of the tracked surface f = Iso Value. Default 0 (the metaball surface).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetVelocityMethod"
                         default_values="4"
                         name="VelocityMethod"
                         number_of_elements="1">
        <!-- One Entry per vtkSurfaceTracker::VelocityMethods value; the rigid-completion
             properties below show only for value 3 (their GenericDecorator). -->
        <EnumerationDomain name="enum">
          <Entry text="Normal" value="0" />
          <Entry text="Total velocity" value="1" />
          <Entry text="Curvature invariance" value="2" />
          <Entry text="Rigid completion" value="3" />
          <Entry text="Band flow" value="4" />
        </EnumerationDomain>
        <Documentation>
          Which conditions determine the velocity. Default Band flow. Normal:
          v = -f_t grad f / |grad f|^2 (paper Eq. 4), no tangential part. Total velocity: level
          set and unit-normal invariance [Stam and Schmidt 2011]. Curvature invariance: all six
          rows (level set, total velocity, Gaussian and mean curvature invariance), weighted
          (paper Eq. 11). Rigid completion: the level-set and curvature rows; where they say
          nothing, the rigid motion that best fits the rows of a material neighbourhood (see
          Neighbourhood Radius). Band flow: the affine motion of each material neighbourhood
          (at most 20 grid cells across) fitted to the field's band around the surface between
          the frames (the level-set condition for every iso-value near the surface); follows
          non-rigid flow such as SPH fluids.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetTotalVelocityWeight"
                            default_values="0.1"
                            name="TotalVelocityWeight"
                            number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>
          Weight of the total-velocity rows under Curvature invariance. Every row is first
          scaled to velocity units, so 1 is the paper's equal weighting of Eq. 11. Default 0.1:
          these rows assume translation and are wrong under rotation, so they act as a weak
          prior where the curvature rows say nothing. (Total velocity uses them at weight 1.)
          Not negative.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetCurvatureWeight"
                            default_values="1.0"
                            name="CurvatureWeight"
                            number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>
          Weight of the curvature-invariance rows (mean curvature H scaled by l^2, Gaussian
          curvature K by l^3, l the median radius of curvature of the initial surface, see Length Scale). Default 1. Not negative.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetNeighbourhoodRadius"
                            default_values="1.5"
                            name="NeighbourhoodRadius"
                            number_of_elements="1">
        <DoubleRangeDomain max="1000" min="0.001" name="range" />
        <Documentation>
          Rigid completion: radius of the neighbourhood whose rigid motion completes each
          vertex's velocity, in units of the initial surface's median radius of curvature (see
          Length Scale; 1 = the radius of a sphere of the blob's typical curvature). Larger
          follows rigid motion better and true deformation worse. In [0.001, 1000]. Default 1.5.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="VelocityMethod" value="3" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetFairingIterations"
                         default_values="10"
                         name="FairingIterations"
                         number_of_elements="1">
        <IntRangeDomain min="0" name="range" />
        <Documentation>
          Fairing passes per time step (paper Sec. 3.4): one-ring springs with the initial edge
          lengths in the tangent plane, each pass followed by projection. Default 10; 0 disables
          fairing.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetRemeshing"
                         default_values="0"
                         name="Remeshing"
                         number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Isotropic remeshing (Botsch and Kobbelt, on OpenMesh's half-edge operations): the
          initial mesh is remeshed to Target Edge Length, and after each step the mesh is split,
          collapsed, flipped and relaxed where an edge left [4/5, 4/3] of it. When on, the
          output's point and cell counts change: every point array is interpolated (integer
          arrays copied from the nearest vertex, never blended), cell arrays are carried, and
          the point array TrackedPointId follows the material. Field data counts the splits,
          collapses, flips and topology events of each frame. Default off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetTargetEdgeLength"
                            default_values="0"
                            name="TargetEdgeLength"
                            number_of_elements="1">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>
          The edge length remeshing aims at, in length units; 0 is automatic: one grid cell.
          Default 0.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Remeshing" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetTopologyChange"
                         default_values="0"
                         name="TopologyChange"
                         number_of_elements="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Where the mesh and the field disagree (triangles off the surface, parts of the
          field's surface no triangle covers), the mesh is replaced there by the field's contour,
          its arrays carried over by closest point and the region and its seam remeshed, so that
          blobs fuse and split as the field does (with Remeshing off too). The point and cell
          counts then change. Default off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetStartTime"
                            default_values="-1e300"
                            name="StartTime"
                            number_of_elements="1">
        <Documentation>
          Time at which tracking starts: the first time step at or after it. Default -1e300,
          i.e. the first time step. The output's time steps are those from the start on.
        </Documentation>
      </DoubleVectorProperty>
      <Property command="ResetCache"
                name="Reinitialize"
                panel_widget="command_button">
        <Documentation>
          Drop the cached state: the next update tracks again from Start Time.
        </Documentation>
      </Property>
      <DoubleVectorProperty command="SetLevelSetWeight"
                            default_values="1.0"
                            name="LevelSetWeight"
                            number_of_elements="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain min="0" name="range" />
        <Documentation>
          Weight of the level-set row (f_t + grad f . v = 0, scaled by 1 / |grad f|). Default 1.
          Not negative.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetSingularValueThreshold"
                            default_values="0.001"
                            name="SingularValueThreshold"
                            number_of_elements="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>
          Relative damping of the weighted system (Tikhonov, not a cut-off): lambda = this value
          times the largest singular value; directions whose singular value is well below lambda
          get no velocity, those well above it are solved exactly, continuously in between.
          In [0, 1]. Default 0.001.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetCompletionThreshold"
                            default_values="0.3"
                            name="CompletionThreshold"
                            number_of_elements="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain max="1000" min="0" name="range" />
        <Documentation>
          Rigid completion: relative damping of each vertex's own rows toward the
          neighbourhood's rigid velocity: directions whose singular value is well below this
          fraction of the largest take the rigid velocity, directions well above it the rows'
          solution. In [0, 1000]. Default 0.3.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="VelocityMethod" value="3" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty command="SetRigidDamping"
                            default_values="0.001"
                            name="RigidDamping"
                            number_of_elements="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>
          Rigid completion: damping of each neighbourhood's fitted rotation, relative to the
          largest eigenvalue of its translation block, so that an invisible spin falls back to
          none.
          In [0, 1]. Default 0.001.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="VelocityMethod" value="3" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetBandFlowIterations"
                         default_values="3"
                         name="BandFlowIterations"
                         number_of_elements="1"
                         panel_visibility="advanced">
        <IntRangeDomain max="100" min="1" name="range" />
        <Documentation>
          Band flow: warped Gauss-Newton iterations of each neighbourhood's fit per step. More
          carry a fluid surface's attributes farther at first, at a larger velocity error later
          on (on an SPH dam break 4 iterations carry 75 % of the labels at 0.6 s against 64 %
          with 3); each costs one more sampling of the band per fit sample.
          In [1, 100]. Default 3.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="VelocityMethod" value="4" />
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty command="SetCurvatureFormula"
                         default_values="0"
                         name="CurvatureFormula"
                         number_of_elements="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="Kanatani" value="0" />
          <Entry text="Belyaev" value="1" />
        </EnumerationDomain>
        <Documentation>
          Formula for the Gaussian curvature of the implicit surface (the mean curvature is the
          same in both): Kanatani (paper Eq. 9) or Belyaev (paper Appendix A.2). Default
          Kanatani.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty command="SetFairingStiffness"
                            default_values="0.5"
                            name="FairingStiffness"
                            number_of_elements="1"
                            panel_visibility="advanced">
        <DoubleRangeDomain max="1" min="0" name="range" />
        <Documentation>
          Spring stiffness of the fairing: the fraction of the way to the springs' equilibrium
          a vertex moves per pass. In [0, 1]. Default 0.5.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty command="SetAdaptiveStiffness"
                         default_values="0"
                         name="AdaptiveStiffness"
                         number_of_elements="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          When on, each vertex's stiffness is Fairing Stiffness * (1 - Determinacy):
          well-determined vertices are held, poorly determined ones follow their neighbours
          (the paper's "variable spring constants"). Default off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetFairingProjection"
                         default_values="3"
                         name="FairingProjection"
                         number_of_elements="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry text="Each pass" value="0" />
          <Entry text="Once" value="1" />
          <Entry text="Newton step" value="2" />
          <Entry text="Local quadric" value="3" />
        </EnumerationDomain>
        <Documentation>
          When fairing puts its vertices back onto the surface: after every pass (Each pass,
          the paper's scheme, about two field evaluations per vertex and pass); once after
          the last pass, every pass moving the vertices in their tangent planes at the start of
          fairing (Once, about four evaluations per vertex in all); or by one Newton step per
          pass, whose gradient gives the next pass its tangent plane, and a projection after the
          last (Newton step, about 1.2 evaluations per vertex and pass, the paper's errors on
          its scenes but worse labels on an SPH fluid); or on each vertex's second-order model
          of the field (Local quadric: its value, gradient and Hessian at the vertex stand for
          the field within a quarter of a cell of it, taken again where the vertex moves
          farther, and a projection on the field after the last pass; about three evaluations
          per vertex in all where fairing's moves are short). Default Local quadric.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty command="SetProjectionIterations"
                         default_values="10"
                         name="ProjectionIterations"
                         number_of_elements="1"
                         panel_visibility="advanced">
        <IntRangeDomain max="1000" min="1" name="range" />
        <Documentation>
          Newton iterations of each projection onto the surface (paper Eq. 12). In [1, 1000].
          Default 10.
        </Documentation>
      </IntVectorProperty>
      <!-- Shown (read-only) behind the gear, and so also a Python attribute. -->
      <DoubleVectorProperty command="GetLengthScale"
                            information_only="1"
                            name="LengthScale"
                            panel_visibility="advanced">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The length that scales the velocity rows: the median radius of curvature of the
          initial surface (0 before the first update).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty information_only="1"
                            name="TimestepValues">
        <TimeStepsInformationHelper />
        <Documentation>The output's time steps: the input's from Start Time on.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty information_only="1"
                            name="TimeRange">
        <TimeRangeInformationHelper />
        <Documentation>The output's time range.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Velocity">
        <Property name="VelocityMethod" />
        <Property name="TotalVelocityWeight" />
        <Property name="CurvatureWeight" />
        <Property name="NeighbourhoodRadius" />
        <Property name="LevelSetWeight" />
        <Property name="SingularValueThreshold" />
        <Property name="CompletionThreshold" />
        <Property name="RigidDamping" />
        <Property name="BandFlowIterations" />
        <Property name="CurvatureFormula" />
        <Property name="LengthScale" />
      </PropertyGroup>
      <PropertyGroup label="Fairing and projection">
        <Property name="FairingIterations" />
        <Property name="FairingStiffness" />
        <Property name="AdaptiveStiffness" />
        <Property name="FairingProjection" />
        <Property name="ProjectionIterations" />
      </PropertyGroup>
      <PropertyGroup label="Remeshing">
        <Property name="Remeshing" />
        <Property name="TargetEdgeLength" />
        <Property name="TopologyChange" />
      </PropertyGroup>
      <PropertyGroup label="Time">
        <Property name="StartTime" />
        <Property name="Reinitialize" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Surface Tracking" />
        <!-- A plugin's way into the Temporal filters (ParaView's own are listed in the
             client's ParaViewFilters.xml under the category named "Temporal"). -->
        <ShowInMenu category="Temporal" />
      </Hints>
      <!-- End SurfaceTracker -->
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
