service:
  namespace: car7
  domain_id: 3
  input_reliability: reliable
  fleet: {enabled: true, vehicles: [car1, /car2], pattern: "car[0-9]+", max_vehicles: 4}
  odometry: {buffer_size: 100, max_gap_s: 0.5}
maps:
  allowed_dirs: [maps, /srv/maps]
  max_file_mb: 10
  max_points: 100000
  max_requests_per_s: 0.5
  request_burst: 2
  max_pending_loads: 1
  projection: {type: utm, origin: {lat: 49.0, lon: 8.4}}
  startup: maps/town.osm
localizer:
  preset: dcsac
  dcsac: {search_x_m: 5.0, inlier_threshold_m: 0.3}
  graph: {window_frames: 10, robust_loss: dcs}
