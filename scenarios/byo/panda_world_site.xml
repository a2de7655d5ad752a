<!-- Menagerie's Panda (models/menagerie/panda.xml) has no site, and a scenario records one
     (record.site). This wrapper adds a site fixed in the world, so the scenario runs on the
     unmodified model: its ee:x/y/z columns are constant and directedness_ee says nothing. -->
<mujoco>
  <include file="../../models/menagerie/panda.xml"/>
  <worldbody>
    <site name="world_origin" pos="0 0 0"/>
  </worldbody>
</mujoco>
