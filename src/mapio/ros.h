/*
 * mapio/ros.h - what the two halves of the ROS map_server reader share: the
 * YAML file's fields (ros_yaml.c reads them, ros.c loads the image they
 * name). Not installed.
 */
#ifndef IMOABC_MAPIO_ROS_H
#define IMOABC_MAPIO_ROS_H

#include <stdint.h>

#include "mapio/mapio_internal.h"

typedef enum { ROS_TRINARY = 0, ROS_SCALE = 1, ROS_RAW = 2 } ros_mode_t;

enum { Y_IMAGE, Y_RESOLUTION, Y_ORIGIN, Y_NEGATE, Y_OCC, Y_FREE, Y_MODE, Y_COUNT };

typedef struct {
    int32_t seen[Y_COUNT];               /* line of each key, 0 = absent */
    char image[IMOABC_MAPIO_PATH_MAX];   /* as written in the YAML */
    double resolution;                   /* metres per cell */
    double origin[3];                    /* x, y (m), yaw (rad) */
    int32_t negate;
    double occupied_thresh, free_thresh;
    ros_mode_t mode;
} ros_yaml_t;

/* Read and check the YAML file at path into y. Errors: IO, PARSE (with the
 * line and what is wrong in err). */
imoabc_status_t imoabc_ros_yaml_read(const char *path, ros_yaml_t *y, imoabc_map_error_t *err);

#endif /* IMOABC_MAPIO_ROS_H */
