<mujoco>
  <default>
    <geom contype="1" conaffinity="1"/>
    <default class="solid"><geom type="box"/></default>
    <default class="finger">
      <joint axis="1 0 0" type="hinge"/>
      <default class="pad"><site size="0.002"/></default>
    </default>
  </default>
</mujoco>
