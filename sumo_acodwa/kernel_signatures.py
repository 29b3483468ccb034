"""The argument types each compiled kernel is called with, and how long it takes to compile
(2-core machine), for compiling them ahead of a run (:mod:`sumo_acodwa.warmup`). Written by
``python -m sumo_acodwa.warmup --record`` from numba's cache after the tests, the shipped
scenarios and the benchmarks ran; do not edit by hand."""

SIGNATURES: dict[str, tuple[str, ...]] = {
    'sumo_acodwa.prediction._along': (
        "(Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), int64, int64, float64)",
    ),
    'sumo_acodwa.prediction._poses': (
        "(Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 3, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.prediction._prepare': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'A', False, aligned=True), float64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(bool, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
        "(Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(bool, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.geometry._points_parts_kernel': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 3, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.geometry._closest_points': (
        "(float64, float64, float64, Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 3, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.geometry._seg_distance': (
        '(float64, float64, float64, float64, float64, float64)',
    ),
    'sumo_acodwa.geometry.rect_corners_into': (
        "(float64, float64, float64, float64, float64, float64, Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.geometry.rect_part_distance': (
        "(Array(float64, 2, 'C', False, aligned=True), float64, float64, Array(float64, 2, 'C', False, aligned=True), Array(bool, 1, 'C', False, aligned=True), float64, float64, bool)",
    ),
    'sumo_acodwa.geometry._projections': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), float64, float64, float64, float64)",
    ),
    'sumo_acodwa.geometry._separated': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), float64, float64, bool)",
    ),
    'sumo_acodwa.geometry._rect_parts': (
        "(Array(float64, 2, 'C', False, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), bool, Array(float64, 2, 'C', False, aligned=True))",
        "(Array(float64, 2, 'C', False, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', True, aligned=True), bool, Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.geometry._rect_parts_posed': (
        "(Array(float64, 2, 'C', False, aligned=True), float64, float64, Array(float64, 4, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), bool, Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.geometry.rect_disc_signed': (
        '(float64, float64, float64, float64, float64, float64, float64, float64, float64)',
    ),
    'sumo_acodwa.geometry._rect_discs': (
        "(Array(float64, 2, 'C', False, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.raster.tile_cell': (
        "(Array(int64, 1, 'C', False, aligned=True), int64, int64, int64)",
    ),
    'sumo_acodwa.planning.raster._mark_tiles': (
        "(Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64)",
    ),
    'sumo_acodwa.planning.raster._fill_spans': (
        "(Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, Array(uint8, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.raster._zero_border': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64)",
    ),
    'sumo_acodwa.planning.lanes._flat_cell': (
        "(float64, float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True), bool)",
    ),
    'sumo_acodwa.planning.lanes._directions_at': (
        "(Array(float64, 2, 'C', False, aligned=True), float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True), bool, Array(uint16, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.lanes._sides_opposed': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True), bool, Array(uint16, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), float64)",
    ),
    'sumo_acodwa.planning.clearance_field._tiled_edt': (
        "(Array(uint8, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, int64, Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.clearance_field._column_distances': (
        "(Array(uint8, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, int64, Array(int64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.clearance_field._sweep_column': (
        "(Array(uint8, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, int64, int64, int64, int64, bool, Array(int64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.clearance_field._row_envelopes': (
        "(Array(uint8, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, int64, Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.clearance_field._envelope_row': (
        "(Array(uint8, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, int64, int64, int64, Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.clearance_field._lower_envelope': (
        "(Array(int64, 1, 'C', False, aligned=True), int64, int64, Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.clearance_field._crossing': (
        "(Array(int64, 1, 'C', False, aligned=True), int64, int64, int64)",
    ),
    'sumo_acodwa.planning.clearance_field._exact_edge': (
        "(Array(uint8, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, float64, float64, float64, Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.clearance_field._tile_candidates': (
        "(int64, int64, int64, int64, float64, float64, float64, float64, Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.clearance_field._tile_exact': (
        "(Array(uint8, 1, 'C', False, aligned=True), int64, int64, int64, int64, int64, float64, float64, float64, Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.clearance_field.field_lookup': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), float64, float64, float64, float64, int64, int64, float64, float64)",
    ),
    'sumo_acodwa.planning.clearance_field._lookup_many': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), float64, float64, float64, float64, int64, int64, Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
        "(Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), float64, float64, float64, float64, int64, int64, Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.paths._prefix_costs': (
        "(Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), int64)",
    ),
    'sumo_acodwa.planning.paths._remove_loops_flat': (
        "(Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), int64, Array(int64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.paths._sight_cost': (
        "(int64, int64, Array(bool, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), int64, int64)",
    ),
    'sumo_acodwa.planning.paths._prune_flat': (
        "(Array(int64, 1, 'C', False, aligned=True), Array(bool, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), int64, int64)",
    ),
    'sumo_acodwa.planning.paths._octile_line': (
        "(int64, int64, int64, Array(float64, 2, 'C', False, aligned=True), int64, Array(int64, 1, 'C', False, aligned=True), int64)",
    ),
    'sumo_acodwa.planning.paths._taut_flat': (
        "(Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), int64)",
    ),
    'sumo_acodwa.planning.astar._joined4': (
        "(Array(bool, 1, 'C', False, aligned=True), int64, int64, int64, int64)",
    ),
    'sumo_acodwa.planning.aco._colony': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(uint8, 1, 'C', False, aligned=True), Array(int32, 1, 'C', False, aligned=True), bool, Array(int64, 1, 'C', False, aligned=True), int64, int64, int64, int64, int64, Array(int64, 1, 'C', False, aligned=True), float64, float64, float64, float64, bool, float64, bool, float64, Array(int32, 2, 'C', False, aligned=True), Array(int8, 2, 'C', False, aligned=True), Array(int32, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.aco._colony_setup': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), float64, Array(uint8, 1, 'C', False, aligned=True), Array(int32, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, int64, int64, int64)",
    ),
    'sumo_acodwa.planning.aco._colony_update': (
        "(int64, Array(bool, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), float64, Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(int32, 1, 'C', False, aligned=True), bool, int64, float64, float64, float64, bool, bool, float64, Array(int32, 2, 'C', False, aligned=True), Array(int8, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int32, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), float64, float64)",
    ),
    'sumo_acodwa.planning.aco._keep_cheapest': (
        "(int64, int64, Array(bool, 1, 'C', False, aligned=True), Array(int32, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), int64, Array(int64, 1, 'C', False, aligned=True), Array(int32, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64)",
    ),
    'sumo_acodwa.planning.aco._moves_to_goal': (
        "(Array(uint8, 1, 'C', False, aligned=True), Array(int32, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, int64)",
    ),
    'sumo_acodwa.planning.aco._weights': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), float64, Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.aco._walk_ants': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(uint8, 1, 'C', False, aligned=True), Array(int32, 1, 'C', False, aligned=True), bool, Array(int64, 1, 'C', False, aligned=True), int64, int64, int64, int64, int64, float64, Array(int32, 1, 'C', False, aligned=True), int64, Array(int32, 2, 'C', False, aligned=True), Array(int8, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(uint8, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.aco._weightless_draw': (
        "(uint8, Array(float64, 2, 'C', False, aligned=True), int64, Array(uint8, 1, 'C', False, aligned=True), int64, int64, Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.aco._arrivals': (
        "(Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, float64)",
    ),
    'sumo_acodwa.planning.aco._deposit': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), float64, Array(float64, 2, 'C', False, aligned=True), Array(int32, 1, 'C', False, aligned=True), bool, Array(int32, 2, 'C', False, aligned=True), Array(int8, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(bool, 1, 'C', False, aligned=True), float64, float64, bool, Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.analytic._mod2pi': (
        '(float64,)',
    ),
    'sumo_acodwa.planning.analytic._pi2pi': (
        '(float64,)',
    ),
    'sumo_acodwa.planning.analytic.advance': (
        '(float64, float64, float64, int64, float64, float64)',
    ),
    'sumo_acodwa.planning.analytic._ends_in': (
        "(Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64)",
    ),
    'sumo_acodwa.planning.analytic._consider': (
    ),
    'sumo_acodwa.planning.analytic._dubins_words': (
        "(float64, float64, float64, Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.analytic._polar': (
        '(float64, float64)',
    ),
    'sumo_acodwa.planning.analytic._rs_base': (
        '(int64, float64, float64, float64)',
    ),
    'sumo_acodwa.planning.analytic._rs_words': (
        "(float64, float64, float64, Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.analytic.shortest_curve': (
        '(float64, float64, float64, float64, float64, float64, float64, bool)',
    ),
    'sumo_acodwa.planning.hybrid_kernels._lookup': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._seg_dist': (
        '(float64, float64, float64, float64, float64, float64)',
    ),
    'sumo_acodwa.planning.hybrid_kernels._rect_part_dist': (
        "(Array(float64, 2, 'C', False, aligned=True), float64, float64, Array(float64, 2, 'C', False, aligned=True), int64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._exact_clear': (
        "(Tuple((Array(float64, 3, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True))), float64, float64, float64, float64, float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._axis_min': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._boundary_clear': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', True, aligned=True), float64, float64, float64, float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels.footprint_bound': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, Array(float64, 2, 'C', True, aligned=True), float64, float64, float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels.pose_free': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, Array(float64, 2, 'C', True, aligned=True), float64, float64, float64, float64, float64, bool, Array(float64, 1, 'C', False, aligned=True), Tuple((Array(float64, 3, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True))), float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels.path_bounds': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, Array(float64, 2, 'C', True, aligned=True), float64, Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.hybrid_kernels.hold_lipschitz': (
        "(Array(float64, 1, 'C', False, aligned=True), float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._mark_disc_tiles': (
        "(Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, int64, int64, Array(bool, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.hybrid_kernels._stamp': (
        "(Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, Array(uint8, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.hybrid_kernels._coarse_any': (
        "(Array(uint8, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, Array(uint8, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.hybrid_kernels._tiled_index': (
        "(Array(float64, 1, 'C', False, aligned=True), int64, int64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._tiled_at': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), int64, int64)",
        "(Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), int64, int64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._in_mask': (
        "(Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._h_at': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels.dijkstra': (
        "(Array(bool, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), float64, Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.hybrid_kernels._arc_free': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), UniTuple(Array(float64, 1, 'C', False, aligned=True), 2), Array(float64, 2, 'C', True, aligned=True), float64, float64, float64, int64, float64, float64, int64, Tuple((Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))), bool, Tuple((bool, Array(float64, 1, 'C', False, aligned=True), Tuple((Array(float64, 3, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True))))))",
    ),
    'sumo_acodwa.planning.hybrid_kernels._lane_rate': (
        "(Tuple((bool, Array(float64, 1, 'C', False, aligned=True), Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float32, 1, 'C', False, aligned=True))), float64, float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._side_opposed': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._arc_lane': (
        "(Tuple((bool, Array(float64, 1, 'C', False, aligned=True), Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float32, 1, 'C', False, aligned=True))), float64, float64, float64, int64, float64, float64, int64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._grow': (
        "(Array(float64, 2, 'C', False, aligned=True), int64)",
        "(Array(int64, 1, 'C', False, aligned=True), int64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._grow_fill': (
        "(Array(float64, 1, 'C', False, aligned=True), int64, float64)",
        "(Array(uint8, 1, 'C', False, aligned=True), int64, uint8)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._analytic_end': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), UniTuple(Array(float64, 1, 'C', False, aligned=True), 2), Array(float64, 2, 'C', True, aligned=True), Tuple((Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))), bool, Tuple((bool, Array(float64, 1, 'C', False, aligned=True), Tuple((Array(float64, 3, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True))))), Tuple((bool, Array(float64, 1, 'C', False, aligned=True), Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float32, 1, 'C', False, aligned=True))), float64, float64, float64, Array(float64, 1, 'C', False, aligned=True), bool, float64, bool, float64, Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.hybrid_kernels._lattice_cell': (
        "(Array(float64, 1, 'C', False, aligned=True), int64, float64, float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._room_for_tile': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(uint8, 1, 'C', False, aligned=True), int64, int64, int64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._arc_cost': (
        "(Array(float64, 1, 'C', False, aligned=True), Tuple((bool, Array(float64, 1, 'C', False, aligned=True), Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float32, 1, 'C', False, aligned=True))), float64, float64, float64, int64, float64, float64, float64, float64, bool, float64, int64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._clearance_cost': (
        "(Array(float64, 1, 'C', False, aligned=True), float64, float64, float64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._successor': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), UniTuple(Array(float64, 1, 'C', False, aligned=True), 2), Array(float64, 2, 'C', True, aligned=True), Tuple((Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))), bool, Tuple((bool, Array(float64, 1, 'C', False, aligned=True), Tuple((Array(float64, 3, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True))))), Tuple((bool, Array(float64, 1, 'C', False, aligned=True), Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float32, 1, 'C', False, aligned=True))), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), int64, Array(int64, 1, 'C', False, aligned=True), Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), int64, float64, int64, int64, float64, float64, float64, float64, float64, float64, float64, bool)",
    ),
    'sumo_acodwa.planning.hybrid_kernels._room_for_node': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64)",
    ),
    'sumo_acodwa.planning.hybrid_kernels.search': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), UniTuple(Array(float64, 1, 'C', False, aligned=True), 2), Array(float64, 2, 'C', True, aligned=True), Tuple((Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))), bool, Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), bool, float64, float64, float64, Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), int64, float64, Tuple((bool, Array(float64, 1, 'C', False, aligned=True), Tuple((Array(float64, 3, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True))))), Tuple((bool, Array(float64, 1, 'C', False, aligned=True), Array(uint8, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float32, 1, 'C', False, aligned=True))), Array(int64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.footprint_clearance._bound_value': (
        '(float64, float64)',
    ),
    'sumo_acodwa.planning.footprint_clearance._centreline': (
        "(Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), float64, float64, float64, float64, Array(float64, 1, 'C', True, aligned=True))",
    ),
    'sumo_acodwa.planning.footprint_clearance._boundary_bound': (
        "(Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), float64, float64, float64, float64, Array(float64, 2, 'C', True, aligned=True), float64, float64)",
    ),
    'sumo_acodwa.planning.footprint_clearance._exact': (
        "(float64, float64, float64, float64, float64, Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, Array(int64, 1, 'C', False, aligned=True), int64, Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), float64, float64, Array(float64, 1, 'C', True, aligned=True), float64, float64, UniTuple(float64, 3), Array(float64, 2, 'C', True, aligned=True), float64, Array(float64, 2, 'C', True, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.footprint_clearance._exact_many': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), float64, float64, Array(float64, 1, 'C', True, aligned=True), float64, float64, UniTuple(float64, 3), Array(float64, 2, 'C', True, aligned=True), float64, Array(float64, 2, 'C', True, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.footprint_clearance._within_box': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, float64, float64, float64, Array(int64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.footprint_clearance._static_rows': (
        "(int64, int64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), int64, Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), float64, float64, Array(float64, 1, 'C', True, aligned=True), float64, float64, UniTuple(float64, 3), Array(float64, 2, 'C', True, aligned=True), float64, Array(float64, 2, 'C', True, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
        "(int64, int64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', True, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), int64, Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), float64, float64, Array(float64, 1, 'C', True, aligned=True), float64, float64, UniTuple(float64, 3), Array(float64, 2, 'C', True, aligned=True), float64, Array(float64, 2, 'C', True, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
        "(int64, int64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', True, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(bool, 2, 'C', True, aligned=True), int64, Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), float64, float64, Array(float64, 1, 'C', True, aligned=True), float64, float64, UniTuple(float64, 3), Array(float64, 2, 'C', True, aligned=True), float64, Array(float64, 2, 'C', True, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
        "(int64, int64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', True, aligned=True), Array(float64, 1, 'C', True, aligned=True), Array(bool, 2, 'C', False, aligned=True), int64, Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), float64, float64, Array(float64, 1, 'C', True, aligned=True), float64, float64, UniTuple(float64, 3), Array(float64, 2, 'C', True, aligned=True), float64, Array(float64, 2, 'C', True, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
        "(int64, int64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', True, aligned=True), Array(float64, 1, 'C', True, aligned=True), Array(bool, 2, 'C', True, aligned=True), int64, Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), float64, float64, Array(float64, 1, 'C', True, aligned=True), float64, float64, UniTuple(float64, 3), Array(float64, 2, 'C', True, aligned=True), float64, Array(float64, 2, 'C', True, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.footprint_clearance._bounded_row': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, int64, Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Array(float64, 1, 'C', True, aligned=True), float64, float64, Array(float64, 2, 'C', True, aligned=True), float64)",
    ),
    'sumo_acodwa.planning.footprint_clearance._refine_in_doubt': (
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, Array(bool, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Array(float64, 2, 'C', True, aligned=True), float64)",
        "(Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, Array(bool, 1, 'C', True, aligned=True), Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Array(float64, 2, 'C', True, aligned=True), float64)",
    ),
    'sumo_acodwa.planning.footprint_clearance._exact_in_doubt': (
        "(Array(float64, 1, 'C', False, aligned=True), int64, Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, Array(bool, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), float64, float64, Array(float64, 1, 'C', True, aligned=True), float64, float64, UniTuple(float64, 3), Array(float64, 2, 'C', True, aligned=True), float64, Array(float64, 2, 'C', True, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
        "(Array(float64, 1, 'C', False, aligned=True), int64, Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'A', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, Array(bool, 1, 'C', True, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), Tuple((float64, float64, float64, float64, int64, int64, Array(int64, 1, 'C', False, aligned=True))), float64, float64, Array(float64, 1, 'C', True, aligned=True), float64, float64, UniTuple(float64, 3), Array(float64, 2, 'C', True, aligned=True), float64, Array(float64, 2, 'C', True, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(bool, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.dwa._arcs': (
        "(float64, float64, Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True))",
        "(int64, int64, Array(float64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.dwa._covers_distance': (
        "(float64, float64, float64, float64, Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, float64, Array(float64, 2, 'C', False, aligned=True), int64, int64)",
    ),
    'sumo_acodwa.planning.dwa._moving_pairs': (
        "(Array(float64, 3, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.dwa._moving_pairs_posed': (
        "(Array(float64, 3, 'C', False, aligned=True), Array(float64, 3, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.dwa._rear_gap_kernel': (
        "(Array(float64, 3, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), float64, float64, float64, float64, Array(float64, 2, 'C', True, aligned=True), Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.weights._crossing_scan': (
        "(Array(float64, 3, 'C', False, aligned=True), Array(float64, 3, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(bool, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.planning.weights._reward_and_deposit': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(int64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 3, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, float64, float64)",
        "(Array(float64, 2, 'C', False, aligned=True), Array(int64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), int64, int64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 3, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, float64, float64)",
    ),
    'sumo_acodwa.planning.weights._colony': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 4, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, Array(float64, 2, 'C', False, aligned=True), Array(bool, 1, 'C', False, aligned=True), float64, float64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 3, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, float64, float64, Array(float64, 1, 'C', False, aligned=True))",
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 4, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, Array(float64, 2, 'C', False, aligned=True), Array(bool, 1, 'C', False, aligned=True), int64, int64, Array(float64, 3, 'C', False, aligned=True), Array(float64, 3, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), float64, float64, float64, float64, float64, Array(float64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.sim.footprint._locate': (
        "(Array(float64, 2, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(bool, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), float64, float64, float64, int64, int64, float64, Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(float64, 1, 'C', False, aligned=True), Array(float64, 2, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.sim.footprint._lanes_within': (
        "(float64, float64, Array(float64, 2, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), Array(int64, 1, 'C', False, aligned=True), float64, float64, float64, int64, int64, float64, Array(int64, 1, 'C', False, aligned=True))",
    ),
    'sumo_acodwa.sim.footprint._nearest_offset': (
        "(Array(float64, 2, 'C', False, aligned=True), int64, int64, float64, float64)",
    ),
    'sumo_acodwa.sim.footprint._at_offset_2d': (
        "(Array(float64, 2, 'C', False, aligned=True), int64, int64, float64)",
    ),
    'sumo_acodwa.sim.footprint._at_offset_3d': (
        "(Array(float64, 2, 'C', False, aligned=True), int64, int64, float64)",
    ),
}

#: seconds to compile each kernel's signatures (an empty cache, the kernels in the order above)
COMPILE_S: dict[str, float] = {
    'sumo_acodwa.prediction._along': 0.26,
    'sumo_acodwa.prediction._poses': 0.12,
    'sumo_acodwa.prediction._prepare': 1.05,
    'sumo_acodwa.geometry._points_parts_kernel': 0.17,
    'sumo_acodwa.geometry._closest_points': 0.37,
    'sumo_acodwa.geometry._seg_distance': 0.0,
    'sumo_acodwa.geometry.rect_corners_into': 0.06,
    'sumo_acodwa.geometry.rect_part_distance': 0.33,
    'sumo_acodwa.geometry._projections': 0.0,
    'sumo_acodwa.geometry._separated': 0.0,
    'sumo_acodwa.geometry._rect_parts': 0.38,
    'sumo_acodwa.geometry._rect_parts_posed': 0.14,
    'sumo_acodwa.geometry.rect_disc_signed': 0.05,
    'sumo_acodwa.geometry._rect_discs': 0.1,
    'sumo_acodwa.planning.raster.tile_cell': 0.04,
    'sumo_acodwa.planning.raster._mark_tiles': 0.09,
    'sumo_acodwa.planning.raster._fill_spans': 0.08,
    'sumo_acodwa.planning.raster._zero_border': 0.16,
    'sumo_acodwa.planning.lanes._flat_cell': 0.11,
    'sumo_acodwa.planning.lanes._directions_at': 0.24,
    'sumo_acodwa.planning.lanes._sides_opposed': 0.28,
    'sumo_acodwa.planning.clearance_field._tiled_edt': 1.12,
    'sumo_acodwa.planning.clearance_field._column_distances': 0.0,
    'sumo_acodwa.planning.clearance_field._sweep_column': 0.0,
    'sumo_acodwa.planning.clearance_field._row_envelopes': 0.0,
    'sumo_acodwa.planning.clearance_field._envelope_row': 0.0,
    'sumo_acodwa.planning.clearance_field._lower_envelope': 0.0,
    'sumo_acodwa.planning.clearance_field._crossing': 0.0,
    'sumo_acodwa.planning.clearance_field._exact_edge': 1.65,
    'sumo_acodwa.planning.clearance_field._tile_candidates': 0.0,
    'sumo_acodwa.planning.clearance_field._tile_exact': 0.0,
    'sumo_acodwa.planning.clearance_field.field_lookup': 0.08,
    'sumo_acodwa.planning.clearance_field._lookup_many': 0.15,
    'sumo_acodwa.planning.paths._prefix_costs': 0.19,
    'sumo_acodwa.planning.paths._remove_loops_flat': 0.21,
    'sumo_acodwa.planning.paths._sight_cost': 0.12,
    'sumo_acodwa.planning.paths._prune_flat': 0.15,
    'sumo_acodwa.planning.paths._octile_line': 0.26,
    'sumo_acodwa.planning.paths._taut_flat': 0.22,
    'sumo_acodwa.planning.astar._joined4': 0.22,
    'sumo_acodwa.planning.aco._colony': 5.12,
    'sumo_acodwa.planning.aco._colony_setup': 0.0,
    'sumo_acodwa.planning.aco._colony_update': 0.0,
    'sumo_acodwa.planning.aco._keep_cheapest': 0.0,
    'sumo_acodwa.planning.aco._moves_to_goal': 0.0,
    'sumo_acodwa.planning.aco._weights': 0.0,
    'sumo_acodwa.planning.aco._walk_ants': 0.55,
    'sumo_acodwa.planning.aco._weightless_draw': 0.0,
    'sumo_acodwa.planning.aco._arrivals': 0.0,
    'sumo_acodwa.planning.aco._deposit': 0.0,
    'sumo_acodwa.planning.analytic._mod2pi': 0.03,
    'sumo_acodwa.planning.analytic._pi2pi': 0.03,
    'sumo_acodwa.planning.analytic.advance': 0.06,
    'sumo_acodwa.planning.analytic._ends_in': 0.08,
    'sumo_acodwa.planning.analytic._dubins_words': 2.49,
    'sumo_acodwa.planning.analytic._polar': 0.03,
    'sumo_acodwa.planning.analytic._rs_base': 0.16,
    'sumo_acodwa.planning.analytic._rs_words': 0.69,
    'sumo_acodwa.planning.analytic.shortest_curve': 0.56,
    'sumo_acodwa.planning.hybrid_kernels._lookup': 0.14,
    'sumo_acodwa.planning.hybrid_kernels._seg_dist': 0.06,
    'sumo_acodwa.planning.hybrid_kernels._rect_part_dist': 0.24,
    'sumo_acodwa.planning.hybrid_kernels._exact_clear': 0.33,
    'sumo_acodwa.planning.hybrid_kernels._axis_min': 0.35,
    'sumo_acodwa.planning.hybrid_kernels._boundary_clear': 0.18,
    'sumo_acodwa.planning.hybrid_kernels.footprint_bound': 0.28,
    'sumo_acodwa.planning.hybrid_kernels.pose_free': 1.09,
    'sumo_acodwa.planning.hybrid_kernels.path_bounds': 0.11,
    'sumo_acodwa.planning.hybrid_kernels.hold_lipschitz': 0.07,
    'sumo_acodwa.planning.hybrid_kernels._mark_disc_tiles': 0.12,
    'sumo_acodwa.planning.hybrid_kernels._stamp': 0.1,
    'sumo_acodwa.planning.hybrid_kernels._coarse_any': 0.14,
    'sumo_acodwa.planning.hybrid_kernels._tiled_index': 0.06,
    'sumo_acodwa.planning.hybrid_kernels._tiled_at': 0.12,
    'sumo_acodwa.planning.hybrid_kernels._in_mask': 0.08,
    'sumo_acodwa.planning.hybrid_kernels._h_at': 0.08,
    'sumo_acodwa.planning.hybrid_kernels.dijkstra': 1.03,
    'sumo_acodwa.planning.hybrid_kernels._arc_free': 1.68,
    'sumo_acodwa.planning.hybrid_kernels._lane_rate': 0.66,
    'sumo_acodwa.planning.hybrid_kernels._side_opposed': 0.12,
    'sumo_acodwa.planning.hybrid_kernels._arc_lane': 0.65,
    'sumo_acodwa.planning.hybrid_kernels._grow': 1.41,
    'sumo_acodwa.planning.hybrid_kernels._grow_fill': 0.41,
    'sumo_acodwa.planning.hybrid_kernels._analytic_end': 2.42,
    'sumo_acodwa.planning.hybrid_kernels._lattice_cell': 0.1,
    'sumo_acodwa.planning.hybrid_kernels._room_for_tile': 0.22,
    'sumo_acodwa.planning.hybrid_kernels._arc_cost': 0.13,
    'sumo_acodwa.planning.hybrid_kernels._clearance_cost': 0.06,
    'sumo_acodwa.planning.hybrid_kernels._successor': 0.5,
    'sumo_acodwa.planning.hybrid_kernels._room_for_node': 0.38,
    'sumo_acodwa.planning.hybrid_kernels.search': 3.84,
    'sumo_acodwa.planning.footprint_clearance._bound_value': 0.04,
    'sumo_acodwa.planning.footprint_clearance._centreline': 0.09,
    'sumo_acodwa.planning.footprint_clearance._boundary_bound': 0.1,
    'sumo_acodwa.planning.footprint_clearance._exact': 0.56,
    'sumo_acodwa.planning.footprint_clearance._exact_many': 0.3,
    'sumo_acodwa.planning.footprint_clearance._within_box': 0.1,
    'sumo_acodwa.planning.footprint_clearance._static_rows': 4.27,
    'sumo_acodwa.planning.footprint_clearance._bounded_row': 0.0,
    'sumo_acodwa.planning.footprint_clearance._refine_in_doubt': 0.0,
    'sumo_acodwa.planning.footprint_clearance._exact_in_doubt': 0.0,
    'sumo_acodwa.planning.dwa._arcs': 0.28,
    'sumo_acodwa.planning.dwa._covers_distance': 0.09,
    'sumo_acodwa.planning.dwa._moving_pairs': 0.2,
    'sumo_acodwa.planning.dwa._moving_pairs_posed': 0.46,
    'sumo_acodwa.planning.dwa._rear_gap_kernel': 0.69,
    'sumo_acodwa.planning.weights._crossing_scan': 0.18,
    'sumo_acodwa.planning.weights._reward_and_deposit': 0.76,
    'sumo_acodwa.planning.weights._colony': 1.26,
    'sumo_acodwa.sim.footprint._locate': 0.59,
    'sumo_acodwa.sim.footprint._lanes_within': 0.15,
    'sumo_acodwa.sim.footprint._nearest_offset': 0.0,
    'sumo_acodwa.sim.footprint._at_offset_2d': 0.0,
    'sumo_acodwa.sim.footprint._at_offset_3d': 0.0,
}
