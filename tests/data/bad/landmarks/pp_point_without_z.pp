<PickedPoints>
 <point x="1" y="2" name="nose_tip"/>
</PickedPoints>
