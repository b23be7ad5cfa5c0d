format: lanegeo-dataset/1
name: local
map: maps/map.geojson
projection: {type: local}
