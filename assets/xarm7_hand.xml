<!--
  xArm7 (public kinematics, Model 3 link masses) with a five-finger compliant hand.

  Written for kinocatch from the facts listed in SPEC section 3.1/3.2; collision geometry is
  primitive (capsules, boxes, cylinders).  Body frames follow the standard DH table
  (d, alpha, a) = (267,-pi/2,0) (0,pi/2,0) (293,pi/2,52.5) (0,pi/2,77.5) (342.5,pi/2,0)
  (0,-pi/2,76) (97,0,0) mm, so link7's frame equals DH frame 7 (tests/test_kinematics.py).

  Gains, damping and contact parameters that the experiments vary are *overwritten* from
  params.yaml by kinocatch.world.assets.build_model; the values here are only sane defaults so the
  file also loads on its own (e.g. in MuJoCo's viewer).

  Collision groups: robot geoms contype=1 conaffinity=0 (no self-collision), the object
  contype=2 conaffinity=1, the floor contype=1 conaffinity=2.
-->
<mujoco model="xarm7_hand">
  <compiler angle="radian" autolimits="true"/>

  <default>
    <default class="arm">
      <joint axis="0 0 1" armature="0.1" frictionloss="1" actuatorgravcomp="true"/>
      <geom contype="1" conaffinity="0" group="2" rgba="0.9 0.9 0.92 1" density="0"/>
      <position kp="300" inheritrange="1"/>
      <velocity kv="30"/>
    </default>
    <default class="hand">
      <joint axis="-1 0 0" damping="0.08" armature="0.001" range="0 1.6"/>
      <geom contype="1" conaffinity="0" group="2" rgba="0.25 0.25 0.28 1" density="0"
            friction="1.0 0.02 0.002" solref="0.004 1" solimp="0.95 0.99 0.001"/>
      <site size="0.006" rgba="1 0.3 0.3 1" group="4"/>
    </default>
  </default>

  <worldbody>
    <geom name="pedestal" type="cylinder" size="0.09 0.06" pos="0 0 0.06" contype="1"
          conaffinity="0" rgba="0.3 0.3 0.35 1"/>
    <body name="link_base" pos="0 0 0.12" gravcomp="1">
      <inertial pos="0 0 0.09" mass="0.886" diaginertia="0.005 0.005 0.003"/>
      <geom class="arm" name="link_base_geom" type="cylinder" size="0.06 0.09" pos="0 0 0.09"/>
      <body name="link1" pos="0 0 0.267" gravcomp="1">
        <inertial pos="0 0.02 -0.02" mass="2.382" diaginertia="0.006 0.006 0.004"/>
        <joint class="arm" name="joint1" range="-6.283 6.283" damping="10"/>
        <geom class="arm" name="link1_geom" type="capsule" fromto="0 0 -0.07 0 0 0.02" size="0.055"/>
        <body name="link2" quat="1 -1 0 0" gravcomp="1">
          <inertial pos="0 -0.12 0.01" mass="1.869" diaginertia="0.02 0.004 0.02"/>
          <joint class="arm" name="joint2" range="-2.059 2.094" damping="10"/>
          <geom class="arm" name="link2_geom" type="capsule" fromto="0 -0.04 0 0 -0.23 0" size="0.05"/>
          <body name="link3" pos="0 -0.293 0" quat="1 1 0 0" gravcomp="1">
            <inertial pos="0.04 0.02 -0.03" mass="1.638" diaginertia="0.004 0.004 0.003"/>
            <joint class="arm" name="joint3" range="-6.283 6.283" damping="5"/>
            <geom class="arm" name="link3_geom" type="capsule" fromto="0 0 -0.06 0.0525 0 0" size="0.048"/>
            <body name="link4" pos="0.0525 0 0" quat="1 1 0 0" gravcomp="1">
              <inertial pos="0.07 -0.12 0" mass="1.727" diaginertia="0.015 0.003 0.015"/>
              <joint class="arm" name="joint4" range="-0.192 3.927" damping="5"/>
              <geom class="arm" name="link4_elbow" type="capsule" fromto="0 0 0 0.0775 0 0" size="0.045"/>
              <geom class="arm" name="link4_geom" type="capsule" fromto="0.0775 -0.05 0 0.0775 -0.27 0" size="0.042"/>
              <body name="link5" pos="0.0775 -0.3425 0" quat="1 1 0 0" gravcomp="1">
                <inertial pos="0 0.01 0.02" mass="1.320" diaginertia="0.003 0.003 0.002"/>
                <joint class="arm" name="joint5" range="-6.283 6.283" damping="5"/>
                <geom class="arm" name="link5_geom" type="capsule" fromto="0 0 -0.03 0 0 0.02" size="0.045"/>
                <body name="link6" quat="1 1 0 0" gravcomp="1">
                  <inertial pos="0.06 0.02 0" mass="1.325" diaginertia="0.003 0.003 0.002"/>
                  <joint class="arm" name="joint6" range="-1.693 3.142" damping="2"/>
                  <geom class="arm" name="link6_geom" type="capsule" fromto="0 0 0 0.076 0 0" size="0.042"/>
                  <geom class="arm" name="link6_wrist" type="capsule" fromto="0.076 0 0 0.076 0.05 0" size="0.038"/>
                  <body name="link7" pos="0.076 0.097 0" quat="1 -1 0 0" gravcomp="1">
                    <inertial pos="0 0 -0.01" mass="0.170" diaginertia="0.0002 0.0002 0.0002"/>
                    <joint class="arm" name="joint7" range="-6.283 6.283" damping="2"/>
                    <geom class="arm" name="link7_geom" type="cylinder" size="0.035 0.01" pos="0 0 -0.01"/>
                    <site name="flange" pos="0 0 0" size="0.005" group="4"/>

                    <!-- Hand.  Hand frame = flange frame: +z out of the flange (fingers point
                         along +z), +y is the palm normal, fingers curl towards +y. -->
                    <body name="hand" gravcomp="1">
                      <geom class="hand" name="hand_mount" type="cylinder" size="0.03 0.02"
                            pos="0 0 0.02" mass="0.08"/>
                      <geom class="hand" name="palm" type="box" size="0.045 0.015 0.05"
                            pos="0 0 0.09" mass="0.30" rgba="0.3 0.3 0.34 1"/>
                      <site name="palm" pos="0 0.015 0.09" quat="0.70710678 -0.70710678 0 0"
                            size="0.01" rgba="0.2 0.8 0.2 1"/>
                      <!-- fingers: index (ff), middle (mf), ring (rf), little (lf) -->
                      <body name="ff_prox" pos="-0.03375 0.004 0.142" gravcomp="1">
                        <joint class="hand" name="ff_j1"/>
                        <geom class="hand" name="ff_g1" type="capsule" fromto="0 0 0 0 0 0.045" size="0.0085" mass="0.025"/>
                        <body name="ff_mid" pos="0 0 0.045" gravcomp="1">
                          <joint class="hand" name="ff_j2"/>
                          <geom class="hand" name="ff_g2" type="capsule" fromto="0 0 0 0 0 0.025" size="0.0085" mass="0.018"/>
                          <body name="ff_dist" pos="0 0 0.025" gravcomp="1">
                            <joint class="hand" name="ff_j3"/>
                            <geom class="hand" name="ff_g3" type="capsule" fromto="0 0 0 0 0 0.022" size="0.008" mass="0.015"/>
                            <site class="hand" name="ff_tip" pos="0 0 0.022"/>
                          </body>
                        </body>
                      </body>
                      <body name="mf_prox" pos="-0.01125 0.004 0.142" gravcomp="1">
                        <joint class="hand" name="mf_j1"/>
                        <geom class="hand" name="mf_g1" type="capsule" fromto="0 0 0 0 0 0.045" size="0.0085" mass="0.025"/>
                        <body name="mf_mid" pos="0 0 0.045" gravcomp="1">
                          <joint class="hand" name="mf_j2"/>
                          <geom class="hand" name="mf_g2" type="capsule" fromto="0 0 0 0 0 0.025" size="0.0085" mass="0.018"/>
                          <body name="mf_dist" pos="0 0 0.025" gravcomp="1">
                            <joint class="hand" name="mf_j3"/>
                            <geom class="hand" name="mf_g3" type="capsule" fromto="0 0 0 0 0 0.022" size="0.008" mass="0.015"/>
                            <site class="hand" name="mf_tip" pos="0 0 0.022"/>
                          </body>
                        </body>
                      </body>
                      <body name="rf_prox" pos="0.01125 0.004 0.142" gravcomp="1">
                        <joint class="hand" name="rf_j1"/>
                        <geom class="hand" name="rf_g1" type="capsule" fromto="0 0 0 0 0 0.045" size="0.0085" mass="0.025"/>
                        <body name="rf_mid" pos="0 0 0.045" gravcomp="1">
                          <joint class="hand" name="rf_j2"/>
                          <geom class="hand" name="rf_g2" type="capsule" fromto="0 0 0 0 0 0.025" size="0.0085" mass="0.018"/>
                          <body name="rf_dist" pos="0 0 0.025" gravcomp="1">
                            <joint class="hand" name="rf_j3"/>
                            <geom class="hand" name="rf_g3" type="capsule" fromto="0 0 0 0 0 0.022" size="0.008" mass="0.015"/>
                            <site class="hand" name="rf_tip" pos="0 0 0.022"/>
                          </body>
                        </body>
                      </body>
                      <body name="lf_prox" pos="0.03375 0.004 0.142" gravcomp="1">
                        <joint class="hand" name="lf_j1"/>
                        <geom class="hand" name="lf_g1" type="capsule" fromto="0 0 0 0 0 0.045" size="0.0085" mass="0.025"/>
                        <body name="lf_mid" pos="0 0 0.045" gravcomp="1">
                          <joint class="hand" name="lf_j2"/>
                          <geom class="hand" name="lf_g2" type="capsule" fromto="0 0 0 0 0 0.025" size="0.0085" mass="0.018"/>
                          <body name="lf_dist" pos="0 0 0.025" gravcomp="1">
                            <joint class="hand" name="lf_j3"/>
                            <geom class="hand" name="lf_g3" type="capsule" fromto="0 0 0 0 0 0.022" size="0.008" mass="0.015"/>
                            <site class="hand" name="lf_tip" pos="0 0 0.022"/>
                          </body>
                        </body>
                      </body>
                      <!-- thumb: rooted low on the palm's side, pointing sideways and up, it curls
                           towards the palm normal and closes the cup from the side. -->
                      <body name="th_prox" pos="0.05 0.006 0.059" quat="0.8660254 0 0.5 0" gravcomp="1">
                        <joint class="hand" name="th_j1"/>
                        <geom class="hand" name="th_g1" type="capsule" fromto="0 0 0 0 0 0.045" size="0.009" mass="0.03"/>
                        <body name="th_mid" pos="0 0 0.045" gravcomp="1">
                          <joint class="hand" name="th_j2"/>
                          <geom class="hand" name="th_g2" type="capsule" fromto="0 0 0 0 0 0.025" size="0.0085" mass="0.02"/>
                          <body name="th_dist" pos="0 0 0.025" gravcomp="1">
                            <joint class="hand" name="th_j3"/>
                            <geom class="hand" name="th_g3" type="capsule" fromto="0 0 0 0 0 0.022" size="0.008" mass="0.015"/>
                            <site class="hand" name="th_tip" pos="0 0 0.022"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <fixed name="ff_syn"><joint joint="ff_j1" coef="1"/><joint joint="ff_j2" coef="1"/><joint joint="ff_j3" coef="1"/></fixed>
    <fixed name="mf_syn"><joint joint="mf_j1" coef="1"/><joint joint="mf_j2" coef="1"/><joint joint="mf_j3" coef="1"/></fixed>
    <fixed name="rf_syn"><joint joint="rf_j1" coef="1"/><joint joint="rf_j2" coef="1"/><joint joint="rf_j3" coef="1"/></fixed>
    <fixed name="lf_syn"><joint joint="lf_j1" coef="1"/><joint joint="lf_j2" coef="1"/><joint joint="lf_j3" coef="1"/></fixed>
    <fixed name="th_syn"><joint joint="th_j1" coef="1"/><joint joint="th_j2" coef="1"/><joint joint="th_j3" coef="1"/></fixed>
  </tendon>

  <actuator>
    <!-- arm: joint impedance = position (stiffness) + velocity (damping) servo per joint;
         the joint's actuatorfrcrange (set from params) limits their sum plus gravity compensation. -->
    <position class="arm" name="kp1" joint="joint1"/>
    <position class="arm" name="kp2" joint="joint2"/>
    <position class="arm" name="kp3" joint="joint3"/>
    <position class="arm" name="kp4" joint="joint4"/>
    <position class="arm" name="kp5" joint="joint5"/>
    <position class="arm" name="kp6" joint="joint6"/>
    <position class="arm" name="kp7" joint="joint7"/>
    <velocity class="arm" name="kv1" joint="joint1"/>
    <velocity class="arm" name="kv2" joint="joint2"/>
    <velocity class="arm" name="kv3" joint="joint3"/>
    <velocity class="arm" name="kv4" joint="joint4"/>
    <velocity class="arm" name="kv5" joint="joint5"/>
    <velocity class="arm" name="kv6" joint="joint6"/>
    <velocity class="arm" name="kv7" joint="joint7"/>
    <!-- hand: one low-stiffness, force-limited position servo per finger synergy (tendon) -->
    <position name="ff_act" tendon="ff_syn" kp="1.5" ctrlrange="0 4.8" forcerange="-1.5 1.5"/>
    <position name="mf_act" tendon="mf_syn" kp="1.5" ctrlrange="0 4.8" forcerange="-1.5 1.5"/>
    <position name="rf_act" tendon="rf_syn" kp="1.5" ctrlrange="0 4.8" forcerange="-1.5 1.5"/>
    <position name="lf_act" tendon="lf_syn" kp="1.5" ctrlrange="0 4.8" forcerange="-1.5 1.5"/>
    <position name="th_act" tendon="th_syn" kp="1.5" ctrlrange="0 4.8" forcerange="-1.5 1.5"/>
  </actuator>
</mujoco>
