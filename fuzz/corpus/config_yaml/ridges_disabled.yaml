ridges:
  keypoint: {enabled: false}
  object: {enabled: false}
  text: {enabled: false}
