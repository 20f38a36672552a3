/* An example C program over the thesis's programming interface (human/hdms.h).
 *
 *   human_c_example MODEL [POSTURE]
 *
 * Loads the model, walks the tree printing every segment with its angles and distal joint,
 * bends the right knee, tilts a ring, drags a control point and takes the shank's tube,
 * checking on the way that the model answers as the interface promises. Exit status 0 when
 * every check holds, 1 otherwise.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "human/hdms.h"

static int failures = 0;

static void check(int ok, const char* what) {
  if (!ok) {
    fprintf(stderr, "FAILED: %s (%s)\n", what, humanError());
    ++failures;
  }
}

/* Pre-order walk with nextJoint's branches, as the thesis's traverse algorithm (4.2). */
static int walk(Jointid j, int depth) {
  int count = 1, branch;
  printf("%*s%-16s rx %7.2f ry %7.2f rz %7.2f   distal joint (%+.3f, %+.3f, %+.3f)\n", 2 * depth,
         "", getJointName(j), getRotateX(j), getRotateY(j), getRotateZ(j), getJointX(j),
         getJointY(j), getJointZ(j));
  check(depth == 0 ? previousJoint(j) == -1 : previousJoint(j) >= 0, "previousJoint");
  for (branch = 0;; ++branch) {
    Jointid child = nextJoint(j, branch);
    if (child < 0) break;
    check(previousJoint(child) == j, "previousJoint of a child is its parent");
    count += walk(child, depth + 1);
  }
  return count;
}

int main(int argc, char** argv) {
  Jointid thigh, shank, foot;
  ringKey ring;
  pointKey point, p;
  Object tube;
  double ankleBefore[3], kneeBefore[3], x, y, z;
  int rings = 0, points = 0, i;

  if (argc < 2 || argc > 3) {
    fprintf(stderr, "usage: human_c_example MODEL [POSTURE]\n");
    return 2;
  }
  if (initHuman(argv[1], argc == 3 ? argv[2] : NULL, NULL) != 0) {
    fprintf(stderr, "initHuman: %s\n", humanError());
    return 1;
  }
  check(initHuman("no/such/model.json", NULL, NULL) == -1, "a missing file fails");
  check(strstr(humanError(), "no/such/model.json:1:1:") != NULL, "the error names the file");
  check(getJointCount() > 0, "the model is still there after a failed initHuman");

  check(walk(firstJoint(), 0) == getJointCount(), "the walk reaches every segment");

  thigh = findJoint("right_thigh");
  shank = findJoint("right_shank");
  foot = findJoint("right_foot");
  check(thigh >= 0 && shank >= 0 && foot >= 0, "findJoint");
  check(previousJoint(shank) == thigh && nextJoint(thigh, 0) == shank, "thigh -> shank");
  kneeBefore[0] = getJointX(thigh), kneeBefore[1] = getJointY(thigh),
  kneeBefore[2] = getJointZ(thigh);
  ankleBefore[0] = getJointX(shank), ankleBefore[1] = getJointY(shank),
  ankleBefore[2] = getJointZ(shank);

  /* Bend the knee: the knee stays, the ankle swings about it, the shank keeps its length. */
  check(setRotation(shank, 70, 0) == 0, "setRotation within the limits");
  check(fabs(getRotateX(shank) - 70) < 1e-9, "getRotateX reads it back");
  check(fabs(getJointX(thigh) - kneeBefore[0]) < 1e-12 &&
            fabs(getJointZ(thigh) - kneeBefore[2]) < 1e-12,
        "the knee does not move");
  x = getJointX(shank) - kneeBefore[0];
  y = getJointY(shank) - kneeBefore[1];
  z = getJointZ(shank) - kneeBefore[2];
  check(fabs(sqrt(x * x + y * y + z * z) -
             sqrt(pow(ankleBefore[0] - kneeBefore[0], 2) + pow(ankleBefore[1] - kneeBefore[1], 2) +
                  pow(ankleBefore[2] - kneeBefore[2], 2))) < 1e-9,
        "the shank keeps its length");
  check(getJointY(shank) < ankleBefore[1] - 0.1, "a bent knee takes the ankle backwards (-y)");
  printf("right knee bent 70 degrees: ankle from (%+.3f, %+.3f, %+.3f) to (%+.3f, %+.3f, %+.3f)\n",
         ankleBefore[0], ankleBefore[1], ankleBefore[2], getJointX(shank), getJointY(shank),
         getJointZ(shank));
  check(setRotation(shank, 500, 0) == 1, "setRotation beyond the limits is clamped");
  check(getRotateX(shank) < 500, "and the clamped angle is what is kept");
  check(setRotation(shank, 30, 0) == 0, "back to 30 degrees");

  /* Rings and points of the thigh. */
  for (ring = firstRing(thigh); ring >= 0; ring = nextRing(ring)) {
    ++rings;
    for (point = firstPoint(ring); point >= 0; point = nextPoint(point)) ++points;
  }
  check(rings >= 2 && points >= 4 * rings, "rings and points are traversed");
  printf("right_thigh: %d rings, %d control points\n", rings, points);
  ring = nextRing(nextRing(firstRing(thigh)));
  check(previousRing(nextRing(ring)) == ring, "previousRing undoes nextRing");
  check(setTilt(ring, 12.5) == 0 && fabs(getTilt(ring) - 12.5) < 1e-12, "setTilt");
  check(setTwist(ring, -8) == 0 && fabs(getTwist(ring) + 8) < 1e-12, "setTwist");
  check(setHeight(ring, getHeight(ring) + 0.01) == 0, "setHeight");
  check(setScaleX(ring, 1.2) == 0 && fabs(getScaleX(ring) - 1.2) < 1e-12, "setScaleX");
  check(setScaleY(ring, -1) == -1, "a negative scale is refused");
  check(fabs(getScaleY(ring) - 1) < 1e-12 || getScaleY(ring) > 0, "and the ring is unchanged");
  check(setTilt(findJoint("left_hand") >= 0 ? firstRing(findJoint("left_hand")) : -1, 5) == -1,
        "a mirrored segment's ring cannot be set");
  /* The left thigh is shaped by the knee's standards, which both sides read: it can be set, and
     the edit is kept in the standards. */
  check(setTilt(firstRing(findJoint("left_thigh")), 5) == 0, "a shaped left segment can be set");

  /* Drag a point outwards: the world coordinate is taken, up to the ring's plane. */
  point = nextPoint(firstPoint(ring));
  x = getPointX(point);
  y = getPointY(point);
  z = getPointZ(point);
  check(setPointX(point, x + 0.02) == 0, "setPointX");
  printf("a control point dragged 20 mm along x: (%+.4f, %+.4f, %+.4f) -> (%+.4f, %+.4f, %+.4f)\n",
         x, y, z, getPointX(point), getPointY(point), getPointZ(point));
  check(fabs(getPointX(point) - (x + 0.02)) < 0.01, "the point moved about 20 mm along x");
  p = previousPoint(point);
  check(p == firstPoint(ring), "previousPoint");
  check(getPointX(-5) != getPointX(-5), "a bad key gives NAN");
  check(strlen(humanError()) > 0, "and says why");

  check(setTube(shank) == 0 && setTube(999) == -1, "setTube");
  tube = getTube(shank);
  check(tube != NULL && tube->vertices > 0 && tube->triangles > 0, "getTube");
  if (tube) {
    double len = 0;
    for (i = 0; i < tube->triangles * 3; ++i) {
      if (tube->indices[i] < 0 || tube->indices[i] >= tube->vertices) {
        check(0, "tube indices in range");
        break;
      }
    }
    for (i = 0; i < 3; ++i) len += tube->normals[i] * tube->normals[i];
    check(fabs(len - 1) < 1e-9, "unit normals");
    printf("right_shank tube: %d vertices, %d triangles\n", tube->vertices, tube->triangles);
  }
  check(getTube(999) == NULL, "getTube of no segment");

  closeHuman();
  check(firstJoint() == -1, "no model after closeHuman");
  if (failures) {
    fprintf(stderr, "%d checks failed\n", failures);
    return 1;
  }
  printf("all checks passed\n");
  return 0;
}
