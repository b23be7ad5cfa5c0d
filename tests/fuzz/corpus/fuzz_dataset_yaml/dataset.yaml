format: lanegeo-dataset/1
name: town-rural-01
map: map.osm
projection:
  type: utm
  origin: {lat: 49.0, lon: 8.4}
odometry: odometry.tum
detections: detections.jsonl
groundtruth: groundtruth.tum
frame_rate_hz: 10
