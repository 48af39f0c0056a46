#include "freespace/free_space_config.hpp"

namespace percept::freespace {

void FreeSpaceConfig::register_all(settings::Registry& r) {
  r.add("free_space.enabled", &enabled,
        "find free floor by template matching (seed 001); needs a floor model, see --capture-floor");
  r.add("free_space.model", &model, "floor template file; a relative path is in the models folder");
  r.add("free_space.capture_at_start", &capture_at_start,
        "capture the floor model from the first images (the floor in view must be clear) and save it to "
        "free_space.model; also perceptd --capture-floor or the (capture_floor) command");
  r.add("free_space.rows", &rows, "grid rows (the paper: 7)");
  r.add("free_space.cols", &cols, "grid columns (the paper: 8)");
  r.add("free_space.tilt_tolerance_deg", &tilt_tolerance_deg,
        "use the floor bank captured nearest the head's tilt if within this many degrees; else every cell is unknown");
  r.add("free_space.max_range_cm", &max_range_cm, "a grid row whose floor lies farther than this gets no template");
  r.add("free_space.capture_frames", &capture_frames, "images of clear floor one capture takes");
  r.add("free_space.polynomial_degree", &polynomial_degree,
        "degree of the polynomial fitted to the clear-floor SAD (eq. 2); 0: each cell's own median");
  r.add("free_space.row_step", &row_step,
        "a capture matches every row_step-th row of a cell (2: half the work; the model keeps it)");
  r.add("free_space.threshold.floor_k", &threshold.floor_k,
        "the threshold on D/E is at least 1 + floor_k x the clear-floor spread");
  r.add("free_space.threshold.ceiling_k", &threshold.ceiling_k,
        "... and at most 1 + ceiling_k x the clear-floor spread");
  r.add("free_space.threshold.cut_margin", &threshold.cut_margin,
        "a byte is an outlier when it differs from the floor by more than this times the clear-floor cut "
        "(the difference clear floor exceeds 1 time in 1000)");
  r.add("free_space.threshold.max_outlier_share", &threshold.max_outlier_share,
        "a cell with a larger share of outlier bytes is occupied (0.005: a ball of 2 cm radius at 2.5 m)");
  r.add("free_space.lighting.enabled", &lighting.enabled, "follow slow changes of light (eq. 12-14)");
  r.add("free_space.lighting.sensitivity", &lighting.sensitivity,
        "largest difference of the free floor's intensity from what the templates expect that is followed, as a share (eq. 13): slow changes stay within it, a sudden step does not");
  r.add("free_space.lighting.relock_frames", &lighting.relock_frames,
        "after this many frames in a row whose light was not followed or that had no free cell, the templates' "
        "brightness is taken afresh from the cells of carpet colour (a change that lasts)");
  r.add("free_space.max_speed_cm_s", &max_speed_cm_s, "suggested speed with the whole centre column free (eq. 4)");
  r.add("free_space.interest_min", &interest_min,
        "the interest operator's response (eq. 6 over D/E; a cell of 1.5 among clear floor gives 4) a peak needs");
  r.add("free_space.reassurance_dir", &reassurance_dir,
        "a folder of LABEL_N.png templates (ball_1.png, goal_1.png ...) matched at the interest peak to name it; "
        "a relative path is in the models folder; empty: none");
  r.add("free_space.reassurance_min_score", &reassurance_min_score,
        "the normalised correlation (-1..1) a template needs to name the peak");
  r.add("free_space.voting.frames", &voting.frames, "frames the suggested motion is voted over (1: no filter)");
  r.add("free_space.voting.sector_deg", &voting.sector_deg, "headings within one sector of this width vote alike");
}

}  // namespace percept::freespace
